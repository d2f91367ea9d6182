package org.areaprotection.scenario;

/**
 * The orientations a square window of a map can be cut out in, shared by {@code MapMaker}'s crops and
 * {@code calibrate}'s window family so that a window chosen by the one is drawn the same by the other.
 * Orientation {@code t} in 0..7: {@code r0..r3} turn the window a quarter clockwise per step; {@code m0..m3}
 * mirror it left to right first, then turn it the same.
 */
public final class MapWindow {
    /** The 8 orientations' names, indexed by {@code t}. */
    public static final String[] TRANSFORMS = {"r0", "r1", "r2", "r3", "m0", "m1", "m2", "m3"};

    private MapWindow() {
    }

    /**
     * Which cell of the untransformed {@code size x size} window cell (x, y) of the window in orientation
     * {@code t} shows, as {@code v * size + u} (u the column, v the row). O(1), no allocation.
     *
     * @throws IllegalArgumentException for t outside 0..7 or (x, y) outside the window
     */
    public static int source(int x, int y, int size, int t) {
        if (t < 0 || t >= TRANSFORMS.length || x < 0 || y < 0 || x >= size || y >= size) {
            throw new IllegalArgumentException("cell " + x + "," + y + " of a " + size + "-cell window in orientation " + t);
        }
        // undo the quarter turns (clockwise: (u, v) -> (size-1-v, u)), then the mirror
        int u = x;
        int v = y;
        for (int k = 0; k < t % 4; k++) {
            int pu = v;
            int pv = size - 1 - u;
            u = pu;
            v = pv;
        }
        if (t >= 4) {
            u = size - 1 - u;
        }
        return v * size + u;
    }

    /** The share of a block's cells, in percent, that must be passable for the reduced cell to be ({@link #reducedRows}). */
    public static final int HALF_FREE = 50;

    /**
     * The rows of {@code source} reduced {@code hundredths}/100 : 1, a block free when at least half of it is:
     * {@link #reducedRows(org.areaprotection.grid.GridMap, int, int)} with {@link #HALF_FREE}.
     *
     * @throws IllegalArgumentException for a factor below 100 or one that leaves no cell
     */
    public static String[] reducedRows(org.areaprotection.grid.GridMap source, int hundredths) {
        return reducedRows(source, hundredths, HALF_FREE);
    }

    /**
     * The rows of {@code source} reduced {@code hundredths}/100 : 1: cell (x, y) stands for the block of
     * columns {@code floor(x * f) .. floor((x + 1) * f) - 1} (f the factor) and the rows likewise; it is {@code .}
     * when at least {@code freePercent} percent of the block is passable, else the block's commonest blocked
     * character (ties: the lowest). The result has {@code floor(width / f)} columns and {@code floor(height / f)}
     * rows; a factor of 100 hundredths copies the map (any share of a 1-cell block is the cell itself). Exact
     * integer blocks, O(source cells).
     *
     * @throws IllegalArgumentException for a factor below 100, one that leaves no cell, or a share outside 1..100
     */
    public static String[] reducedRows(org.areaprotection.grid.GridMap source, int hundredths, int freePercent) {
        int w = (int) (source.width() * 100L / Math.max(1, hundredths));
        int h = (int) (source.height() * 100L / Math.max(1, hundredths));
        if (hundredths < 100 || w < 1 || h < 1) {
            throw new IllegalArgumentException("factor " + hundredths + "/100 for a " + source.width() + "x" + source.height() + " map");
        }
        if (freePercent < 1 || freePercent > 100) {
            throw new IllegalArgumentException("free share " + freePercent + "%: must be 1..100");
        }
        String[] rows = new String[h];
        int[] count = new int[Character.MAX_VALUE + 1];
        StringBuilder row = new StringBuilder(w);
        for (int y = 0; y < h; y++) {
            int sy0 = (int) (y * (long) hundredths / 100);
            int sy1 = (int) ((y + 1) * (long) hundredths / 100);
            row.setLength(0);
            for (int x = 0; x < w; x++) {
                int sx0 = (int) (x * (long) hundredths / 100);
                int sx1 = (int) ((x + 1) * (long) hundredths / 100);
                int free = 0;
                char common = '@';
                for (int sy = sy0; sy < sy1; sy++) {
                    for (int sx = sx0; sx < sx1; sx++) {
                        int cell = source.cell(sx, sy);
                        if (source.isPassable(cell)) {
                            free++;
                        } else {
                            char c = source.terrain(cell);
                            count[c]++;
                            if (count[c] > count[common] || (count[c] == count[common] && c < common)) {
                                common = c;
                            }
                        }
                    }
                }
                for (int sy = sy0; sy < sy1; sy++) { // clear the counts for the next block
                    for (int sx = sx0; sx < sx1; sx++) {
                        count[source.terrain(source.cell(sx, sy))] = 0;
                    }
                }
                row.append(100L * free >= (long) freePercent * (sx1 - sx0) * (sy1 - sy0) ? '.' : common);
            }
            rows[y] = row.toString();
        }
        return rows;
    }

    /**
     * The rows of {@code map} with its pockets closed: every free cell outside the largest 4-connected
     * component of free cells (the first found of equal ones) becomes the commonest obstacle character of
     * the map (ties: the lowest; {@code @} if it has none), every other cell keeps its character. O(cells).
     */
    public static String[] closedRows(org.areaprotection.grid.GridMap map) {
        int n = map.cells();
        int[] component = new int[n];
        int[] size = new int[n];
        int components = org.areaprotection.grid.Components.label(map, null, component, size, new int[n]);
        int best = -1; // labels follow each component's lowest cell: the first of equal largest ones
        for (int id = 0; id < components; id++) {
            if (best < 0 || size[id] > size[best]) {
                best = id;
            }
        }
        int[] count = new int[Character.MAX_VALUE + 1];
        char common = '@';
        for (int c = 0; c < n; c++) {
            if (!map.isPassable(c)) {
                char t = map.terrain(c);
                count[t]++;
                if (count[t] > count[common] || (count[t] == count[common] && t < common)) {
                    common = t;
                }
            }
        }
        String[] rows = new String[map.height()];
        StringBuilder row = new StringBuilder(map.width());
        for (int y = 0; y < map.height(); y++) {
            row.setLength(0);
            for (int x = 0; x < map.width(); x++) {
                int c = map.cell(x, y);
                row.append(map.isPassable(c) && component[c] != best ? common : map.terrain(c));
            }
            rows[y] = row.toString();
        }
        return rows;
    }
}
