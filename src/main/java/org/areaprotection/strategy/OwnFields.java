package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * The distance fields of a planner that may not use the map's cache (multi-stage's {@link CutManning},
 * one per run) on maps of at most {@code CutManning.FIELD_CELLS} cells: the cut cells and targets a run
 * measures from recur from replan to replan, so each costs one BFS per run. At most
 * {@link #RUN_FIELD_INTS} ints (16 MB) in all, the oldest replaced first. Fields the caller already
 * holds (multi-stage's of its targets, made for learning) may be lent ({@link #lend}) and are read
 * instead: the same distances without a second BFS per target. Not thread-safe.
 */
final class OwnFields {
    private static final int RUN_FIELD_INTS = 1 << 22;

    private final GridMap map;
    private final int[][] fields; // slot -> field
    private final int[] cellOfSlot; // slot -> its cell, or -1
    private final int[] slotOfCell; // cell -> its slot, or -1
    private int[] queue;
    private int nextSlot;
    /** Cell -> index into {@link #lent} of a field lent for it, or -1; null when none was lent. */
    private int[] lentSlot;
    private DistanceField[] lent;

    OwnFields(GridMap map) {
        this.map = map;
        int slots = RUN_FIELD_INTS / Math.max(1, map.cells());
        fields = new int[slots][];
        cellOfSlot = new int[slots];
        slotOfCell = new int[map.cells()];
        Arrays.fill(cellOfSlot, -1);
        Arrays.fill(slotOfCell, -1);
    }

    /**
     * Lends exact distance fields of these cells, read from now on instead of fields of this store's own;
     * kept, not copied.
     *
     * @throws IllegalArgumentException on arrays of different lengths, a cell off the map or a field of
     *                                  another size
     */
    void lend(int[] cells, DistanceField[] given) {
        if (cells.length != given.length) {
            throw new IllegalArgumentException(given.length + " fields for " + cells.length + " cells");
        }
        int[] slot = new int[map.cells()];
        Arrays.fill(slot, -1);
        for (int i = 0; i < cells.length; i++) {
            if (cells[i] < 0 || cells[i] >= map.cells() || given[i].cells() != map.cells()) {
                throw new IllegalArgumentException("field " + i + ": cell " + cells[i] + " or its size does not fit the map");
            }
            slot[cells[i]] = i;
        }
        lentSlot = slot;
        lent = given.clone();
    }

    /**
     * Writes into {@code out[j]} the distance from {@code start} to {@code members[j]} when it is at most
     * {@code radius}, else {@link BottleneckMatching#NONE}: from a lent field, a kept one, or one computed
     * now into the oldest slot (one BFS).
     */
    void distances(int start, int[] members, int radius, int[] out) {
        if (lentSlot != null && lentSlot[start] >= 0) {
            CutManning.readWithin(lent[lentSlot[start]], members, radius, out);
            return;
        }
        int[] f = field(start);
        for (int j = 0; j < out.length; j++) {
            out[j] = CutManning.within(f[members[j]], radius);
        }
    }

    /** This store's own field of {@code cell}: kept, or computed into the oldest slot. */
    private int[] field(int cell) {
        int slot = slotOfCell[cell];
        if (slot >= 0) {
            return fields[slot];
        }
        slot = nextSlot;
        nextSlot = (nextSlot + 1) % fields.length;
        if (cellOfSlot[slot] >= 0) {
            slotOfCell[cellOfSlot[slot]] = -1;
        }
        if (fields[slot] == null) {
            fields[slot] = new int[map.cells()];
        }
        if (queue == null) {
            queue = new int[map.cells()];
        }
        DistanceFields.bfs(map, cell, fields[slot], queue);
        cellOfSlot[slot] = cell;
        slotOfCell[cell] = slot;
        return fields[slot];
    }
}
