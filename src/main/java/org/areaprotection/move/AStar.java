package org.areaprotection.move;

import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * A* on the 4-connected grid with dense int nodes, for one run at a time.
 *
 * <p>Why this form is fast: every per-node record (g, parent, open/closed mark) lives in a primitive
 * array sized once per map; a search-id stamp tells current records from stale ones, so starting a
 * search clears nothing and a search costs only what it visits. The open list is one reusable binary
 * heap of primitive keys. Blocked cells are given as arrays too: the occupant of each cell with the
 * range of agent ids that count as obstacles, and an optional stamp array of extra blocked cells
 * (local repair).
 *
 * <p>The heuristic is the exact static-map distance field of the goal or, for runs with too many goals
 * to keep one field each, the larger of the Manhattan distance and the distance to the nearest of the
 * team's goals. Both are consistent, so a node is final when popped. Ties on f go to the smaller h (the deeper node), then to the earlier push: a
 * fixed rule, so searches are deterministic.
 */
final class AStar {
    private final GridMap map;
    private final int[] g;
    private final int[] parent;
    private final int[] seen;   // == search id: g/parent valid for this search
    private final int[] closed; // == search id: expanded
    private int searchId;
    private long[] heapKeys = new long[256];
    private int[] heapCells = new int[256];
    private int heapSize;
    private long expanded;

    AStar(GridMap map) {
        this.map = map;
        int cells = map.cells();
        g = new int[cells];
        parent = new int[cells];
        seen = new int[cells];
        closed = new int[cells];
    }

    /** Total nodes expanded by this instance, for benchmarks. */
    long expanded() {
        return expanded;
    }

    /**
     * Finds a shortest path from {@code start} to {@code goal} avoiding blocked cells.
     *
     * <p>A cell is blocked when it is statically blocked, when {@code occupant[c]} lies in
     * {@code [blockLo, blockHi)}, when {@code extra != null && extra[c] == extraStamp}, or when
     * {@code settled != null && settled[c]}. The start is
     * never blocked. The path is written reversed into {@code out}: {@code out[0]} is the goal and
     * {@code out[len - 1]} the first step, so following it pops from the end.
     *
     * @param h heuristic: the goal's distance field, or a field of distances to a set of cells that
     *     contains the goal (a lower bound on the distance to the goal)
     * @param withManhattan whether to take the larger of {@code h} and the Manhattan distance: needed
     *     when {@code h} is a set's field, pointless (but harmless) when it is the goal's own
     * @return the path length in moves (0 when start == goal), or -1 when no path exists; when the
     *     returned length exceeds {@code out.length} nothing is written and the caller must grow the
     *     buffer to at least that size and search again
     */
    int search(int start, int goal, int[] h, boolean withManhattan, int[] occupant, int blockLo, int blockHi, int[] extra,
            int extraStamp, boolean[] settled, int[] out) {
        if (start == goal) {
            return 0;
        }
        if (h[start] == DistanceFields.UNREACHABLE || isBlocked(goal, occupant, blockLo, blockHi, extra, extraStamp, settled)) {
            return -1;
        }
        int id = nextId();
        heapSize = 0;
        g[start] = 0;
        parent[start] = -1;
        seen[start] = id;
        int w = map.width();
        int cells = map.cells();
        int gx = goal % w;
        int gy = goal / w;
        this.h = h;
        this.withManhattan = withManhattan;
        this.occupant = occupant;
        this.blockLo = blockLo;
        this.blockHi = blockHi;
        this.extra = extra;
        this.extraStamp = extraStamp;
        this.settled = settled;
        this.gx = gx;
        this.gy = gy;
        int h0 = withManhattan ? Math.max(h[start], Math.abs(start % w - gx) + Math.abs(start / w - gy)) : h[start];
        push(h0, h0, start);
        while (heapSize > 0) {
            int c = popCell();
            if (closed[c] == id) {
                continue;
            }
            closed[c] = id;
            expanded++;
            if (c == goal) {
                return writePath(start, goal, out);
            }
            int gc = g[c] + 1;
            // the four neighbours in the fixed order up, left, right, down; blocked cells need no test of
            // their own, since every heuristic field here marks them UNREACHABLE
            int x = c % w;
            if (c >= w) {
                relax(c - w, c, gc, id);
            }
            if (x > 0) {
                relax(c - 1, c, gc, id);
            }
            if (x < w - 1) {
                relax(c + 1, c, gc, id);
            }
            if (c + w < cells) {
                relax(c + w, c, gc, id);
            }
        }
        return -1;
    }

    // the current search's inputs, so that relax needs few arguments
    private int[] h;
    private boolean withManhattan;
    private int[] occupant;
    private int blockLo;
    private int blockHi;
    private int[] extra;
    private int extraStamp;
    private boolean[] settled;
    private int gx;
    private int gy;

    private void relax(int v, int c, int gc, int id) {
        if (closed[v] == id || (seen[v] == id && g[v] <= gc)) {
            return;
        }
        int hv = h[v];
        if (hv == DistanceFields.UNREACHABLE || isBlocked(v, occupant, blockLo, blockHi, extra, extraStamp, settled)) {
            return;
        }
        if (withManhattan) {
            int w = map.width();
            hv = Math.max(hv, Math.abs(v % w - gx) + Math.abs(v / w - gy));
        }
        seen[v] = id;
        g[v] = gc;
        parent[v] = c;
        push(gc + hv, hv, v);
    }

    private static boolean isBlocked(int c, int[] occupant, int lo, int hi, int[] extra, int stamp, boolean[] settled) {
        int o = occupant[c];
        return (o >= lo && o < hi) || (extra != null && extra[c] == stamp) || (settled != null && settled[c]);
    }

    private int writePath(int start, int goal, int[] out) {
        int len = g[goal];
        if (len > out.length) {
            return len;
        }
        int i = 0;
        for (int c = goal; c != start; c = parent[c]) {
            out[i++] = c;
        }
        return len;
    }

    private int nextId() {
        if (++searchId == Integer.MAX_VALUE) {
            java.util.Arrays.fill(seen, 0);
            java.util.Arrays.fill(closed, 0);
            searchId = 1;
        }
        return searchId;
    }

    private void push(int f, int hv, int cell) {
        if (heapSize == heapKeys.length) {
            heapKeys = java.util.Arrays.copyOf(heapKeys, heapSize * 2);
            heapCells = java.util.Arrays.copyOf(heapCells, heapSize * 2);
        }
        long key = ((long) f << 32) | (hv & 0xffffffffL);
        int i = heapSize++;
        while (i > 0) {
            int p = (i - 1) >>> 1;
            if (heapKeys[p] <= key) {
                break;
            }
            heapKeys[i] = heapKeys[p];
            heapCells[i] = heapCells[p];
            i = p;
        }
        heapKeys[i] = key;
        heapCells[i] = cell;
    }

    private int popCell() {
        int top = heapCells[0];
        int n = --heapSize;
        if (n > 0) {
            long key = heapKeys[n];
            int cell = heapCells[n];
            int i = 0;
            while (true) {
                int l = 2 * i + 1;
                if (l >= n) {
                    break;
                }
                int r = l + 1;
                int m = (r < n && heapKeys[r] < heapKeys[l]) ? r : l;
                if (heapKeys[m] >= key) {
                    break;
                }
                heapKeys[i] = heapKeys[m];
                heapCells[i] = heapCells[m];
                i = m;
            }
            heapKeys[i] = key;
            heapCells[i] = cell;
        }
        return top;
    }
}
