package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * The flow network of {@link VertexCut}, implicit in the grid: every passable cell c is split into
 * {@code in(c) = 2c -> out(c) = 2c + 1} with capacity {@code cellCap[c]}; neighbour arcs
 * {@code out(u) -> in(v)} are unbounded; the super-source feeds {@code out(s)} of every source cell and
 * {@code out(t)} of every sink feeds the super-sink. Flows live in two int arrays (per cell, per cell and
 * direction), so a 512 x 512 map needs no object per cell and no arc lists; the cells whose flows changed
 * are listed, so that clearing or scaling the flows costs what was pushed, not O(cells). The arrays are package
 * fields: the cut's searches read them in their inner loops.
 */
final class SplitGrid {
    static final int INF = Integer.MAX_VALUE / 2;
    /** Direction d of a neighbour: 0 up, 1 left, 2 right, 3 down; OPP[d] is the way back. */
    static final int[] OPP = {3, 2, 1, 0};

    /** Per cell and direction the passable neighbour, or -1: fixed by the map. */
    final int[] nbr;
    /** Per cell its number of passable neighbours (0..4). */
    final int[] narrow;
    final boolean[] source;
    final boolean[] sink;
    final int[] cellCap;
    final int[] cellFlow;
    final int[] edgeFlow;
    /** Cells whose flow entries {@link #apply} changed since the last {@link #clearFlows}. */
    private final int[] touched;
    private final int[] touchedMark;
    private int touchedCount;
    private int touchStamp = 1;
    /** What {@link #predecessors} found. */
    final int[] predNode = new int[8];
    final byte[] predArc = new byte[8];

    SplitGrid(GridMap map) {
        int cells = map.cells();
        this.source = new boolean[cells];
        this.sink = new boolean[cells];
        this.nbr = new int[4 * cells];
        this.cellCap = new int[cells];
        this.narrow = new int[cells];
        this.cellFlow = new int[cells];
        this.edgeFlow = new int[4 * cells];
        this.touched = new int[cells];
        this.touchedMark = new int[cells];
        int[] out = new int[4];
        int w = map.width();
        for (int c = 0; c < cells; c++) {
            if (!map.isPassable(c)) {
                Arrays.fill(nbr, 4 * c, 4 * c + 4, -1);
                continue;
            }
            int x = c % w;
            nbr[4 * c] = c >= w && map.isPassable(c - w) ? c - w : -1;
            nbr[4 * c + 1] = x > 0 && map.isPassable(c - 1) ? c - 1 : -1;
            nbr[4 * c + 2] = x < w - 1 && map.isPassable(c + 1) ? c + 1 : -1;
            nbr[4 * c + 3] = c + w < cells && map.isPassable(c + w) ? c + w : -1;
            narrow[c] = map.neighbours(c, out);
        }
    }

    /**
     * Residual capacity of arc k of node x (0 when the arc is absent). Arcs of in(c): 0 the cell arc,
     * 1 + d the reverse of {@code out(nb_d) -> in(c)}; of out(c): d to {@code in(nb_d)}, 4 the reverse
     * cell arc, 5 to the super-sink.
     */
    int residual(int x, int k) {
        int c = x >> 1;
        if ((x & 1) == 0) {
            if (k == 0) {
                return cellCap[c] - cellFlow[c];
            }
            int u = nbr[4 * c + k - 1];
            return u < 0 ? 0 : edgeFlow[4 * u + OPP[k - 1]];
        }
        if (k < 4) {
            int v = nbr[4 * c + k];
            return v < 0 || source[v] ? 0 : INF;
        }
        if (k == 4) {
            return source[c] ? 0 : cellFlow[c];
        }
        return sink[c] ? INF : 0;
    }

    /** Every flow back to 0: O(cells whose flows changed since the last call). */
    void clearFlows() {
        for (int i = 0; i < touchedCount; i++) {
            int c = touched[i];
            cellFlow[c] = 0;
            Arrays.fill(edgeFlow, 4 * c, 4 * c + 4, 0);
        }
        touchedCount = 0;
        if (++touchStamp == Integer.MAX_VALUE) {
            Arrays.fill(touchedMark, 0);
            touchStamp = 1;
        }
    }

    /** Multiplies every flow by {@code unit} but source cells' (which carry none): O(cells whose flows changed). */
    void scaleFlows(int unit) {
        for (int i = 0; i < touchedCount; i++) { // flows are 0 elsewhere
            int c = touched[i];
            if (cellCap[c] != INF) {
                cellFlow[c] *= unit;
            }
            for (int e = 4 * c; e < 4 * c + 4; e++) {
                edgeFlow[e] *= unit;
            }
        }
    }

    private void touch(int c) {
        if (touchedMark[c] != touchStamp) {
            touchedMark[c] = touchStamp;
            touched[touchedCount++] = c;
        }
    }

    /** Adds {@code amount} of flow along arc k of node x (see {@link #residual}); remembers the cell changed. */
    void apply(int x, int k, int amount) {
        int c = x >> 1;
        if ((x & 1) == 0) {
            if (k == 0) {
                cellFlow[c] += amount;
                touch(c);
            } else {
                int d = k - 1;
                edgeFlow[4 * nbr[4 * c + d] + OPP[d]] -= amount;
                touch(nbr[4 * c + d]);
            }
        } else if (k < 4) {
            edgeFlow[4 * c + k] += amount;
            touch(c);
        } else if (k == 4) {
            cellFlow[c] -= amount;
            touch(c);
        }
    }

    /**
     * Fills {@code predNode}/{@code predArc} with the nodes p having a residual arc p -> y (and that arc's
     * index among p's arcs); returns how many. Source cells' out-nodes are fed by the super-source, which
     * is left implicit.
     */
    int predecessors(int y) {
        int c = y >> 1;
        int k = 0;
        if ((y & 1) == 0) {
            // in(c): from out(u) over the neighbour arc u -> c; from out(c) over the reverse cell arc
            for (int d = 0; d < 4; d++) {
                int u = nbr[4 * c + d];
                if (u >= 0) {
                    predNode[k] = 2 * u + 1;
                    predArc[k++] = (byte) OPP[d];
                }
            }
            if (cellFlow[c] > 0) {
                predNode[k] = y + 1;
                predArc[k++] = 4;
            }
        } else if (!source[c]) {
            // out(c): from in(c) over the cell arc; from in(v) over the reverse of out(c) -> in(v)
            if (cellFlow[c] < cellCap[c]) {
                predNode[k] = y - 1;
                predArc[k++] = 0;
            }
            for (int d = 0; d < 4; d++) {
                int v = nbr[4 * c + d];
                if (v >= 0 && !source[v] && edgeFlow[4 * c + d] > 0) {
                    predNode[k] = 2 * v;
                    predArc[k++] = (byte) (1 + OPP[d]);
                }
            }
        }
        return k;
    }
}
