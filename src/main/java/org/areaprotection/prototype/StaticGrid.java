package org.areaprotection.prototype;

import java.util.LinkedHashMap;
import java.util.Map;
import org.areaprotection.grid.GridMap;

/**
 * What the prototype's breadth-first searches compute on the static grid (agents ignored), cached for
 * one run: distance fields by source cell, and how many values such a search draws from the map's
 * shared generator.
 *
 * <p>A prototype BFS dequeues every cell of the source's component once and shuffles its list of
 * passable neighbours, so it draws {@code deg - 1} values per cell of degree at least 2 whatever the
 * order: the total is a property of the component ({@link #bfsDraws}). Distance fields follow the
 * prototype's conventions: 0 at the source (which may be an obstacle: the search then starts from its
 * passable neighbours), {@link #INFINITY} on passable cells it cannot reach, 0 on other obstacles.
 * Fields are kept least-recently-used within about 256 MB.
 */
final class StaticGrid {
    /** The prototype's "no path" distance ({@code Constants.INFINITY}). */
    static final int INFINITY = 1_000_000;
    private static final long FIELD_BUDGET_INTS = 1L << 26;

    final GridMap map;
    final int width;
    final int cells;
    final boolean[] passable;
    /** The static grid's components and their BFS draws. */
    private final ForbiddenComponents components;
    private final Map<Integer, int[]> fields;
    private final int[] queue;
    private final int[] nb = new int[4];
    /** Per cell, which 4-neighbours are passable: bit 1 up, 2 left, 4 right, 8 down (no division in the loops). */
    private final byte[] open;

    StaticGrid(GridMap map) {
        this.map = map;
        this.width = map.width();
        this.cells = map.cells();
        this.passable = map.passability();
        this.open = new byte[cells];
        for (int c = 0; c < cells; c++) {
            int x = c % width;
            int bits = 0;
            bits |= c >= width && passable[c - width] ? 1 : 0;
            bits |= x > 0 && passable[c - 1] ? 2 : 0;
            bits |= x < width - 1 && passable[c + 1] ? 4 : 0;
            bits |= c + width < cells && passable[c + width] ? 8 : 0;
            open[c] = (byte) bits;
        }
        this.queue = new int[cells + 1];
        this.components = new ForbiddenComponents(this);
        components.update(new int[cells]); // nothing forbidden: the static grid's components
        int maxFields = (int) Math.max(4, Math.min(4096, FIELD_BUDGET_INTS / Math.max(1, cells)));
        this.fields = new LinkedHashMap<>(16, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<Integer, int[]> e) {
                return size() > maxFields;
            }
        };
    }

    /**
     * The passable 4-neighbours of {@code cell} in the order up, left, right, down, as
     * {@link GridMap#neighbours}, written to {@code out}; returns how many.
     */
    int neighbours(int cell, int[] out) {
        int bits = open[cell];
        int k = 0;
        if ((bits & 1) != 0) {
            out[k++] = cell - width;
        }
        if ((bits & 2) != 0) {
            out[k++] = cell - 1;
        }
        if ((bits & 4) != 0) {
            out[k++] = cell + 1;
        }
        if ((bits & 8) != 0) {
            out[k++] = cell + width;
        }
        return k;
    }

    /** Values a prototype BFS from {@code source} (target unset, or not yet reached) draws. */
    long bfsDraws(int source) {
        return components.bfsDraws(source);
    }

    /** True when both cells are passable and connected on the static grid. */
    boolean connected(int a, int b) {
        return passable[a] && components.reaches(a, b);
    }

    /** The prototype's distances from {@code source} (see the class comment); cached, do not modify. */
    int[] field(int source) {
        int[] f = fields.get(source);
        if (f == null) {
            f = compute(source);
            fields.put(source, f);
        }
        return f;
    }

    private int[] compute(int source) {
        int[] dist = new int[cells];
        for (int c = 0; c < cells; c++) {
            dist[c] = passable[c] ? INFINITY : 0;
        }
        int head = 0;
        int tail = 0;
        dist[source] = 0;
        queue[tail++] = source;
        while (head < tail) {
            int c = queue[head++];
            int k = neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (dist[n] == INFINITY && n != source) {
                    dist[n] = dist[c] + 1;
                    queue[tail++] = n;
                }
            }
        }
        return dist;
    }
}
