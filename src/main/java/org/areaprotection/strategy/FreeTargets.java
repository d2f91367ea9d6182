package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LayeredBfs;

/**
 * The targets still free during an allocation, for the strategies that search outwards from each
 * defender ({@link GreedyStrategy}, {@link StrictGreedyStrategy}) instead of holding a distance field
 * per target. Targets are the view's, sorted by cell; a cell may in principle hold several (each is
 * taken once). Also remembers which searches ran out of cells without meeting a free target: as targets
 * are only ever taken, a later search from any cell such a search reached would find none either.
 *
 * <p>Memory: one byte per map cell plus O(targets); membership O(1), taking O(log targets).
 */
final class FreeTargets {
    private final int[] targets; // sorted cells
    private final boolean[] taken; // per target index
    private final long[] freeHere; // bit per cell: set while a free target lies there
    private int free;
    private int lowest; // every target index below is taken
    private final long[] dry; // bit per cell: reached by a search that met no free target

    FreeTargets(GridMap map, int[] sortedTargets) {
        this.targets = sortedTargets;
        this.taken = new boolean[sortedTargets.length];
        this.freeHere = new long[(map.cells() + 63) >>> 6];
        for (int t : sortedTargets) {
            freeHere[t >>> 6] |= 1L << t;
        }
        this.free = sortedTargets.length;
        this.dry = new long[(map.cells() + 63) >>> 6];
    }

    /** Number of free targets. */
    int count() {
        return free;
    }

    /** Whether a free target lies on {@code cell}. */
    boolean freeAt(int cell) {
        return (freeHere[cell >>> 6] & (1L << cell)) != 0;
    }

    /** The cells holding a free target, in increasing order, each once. O(targets). */
    int[] freeCells() {
        int[] out = new int[free];
        int k = 0;
        for (int i = 0; i < targets.length; i++) {
            if (!taken[i] && (k == 0 || out[k - 1] != targets[i])) {
                out[k++] = targets[i];
            }
        }
        return java.util.Arrays.copyOf(out, k);
    }

    /** The free target of lowest cell index, or -1 when none is left. */
    int lowestFree() {
        while (lowest < targets.length && taken[lowest]) {
            lowest++;
        }
        return lowest < targets.length ? targets[lowest] : -1;
    }

    /**
     * Takes a free target on {@code cell} (the one of lowest index there).
     *
     * @throws IllegalArgumentException when no free target lies on the cell
     */
    void take(int cell) {
        int i = Arrays.binarySearch(targets, cell);
        if (i < 0) {
            throw new IllegalArgumentException("no target on cell " + cell);
        }
        while (i > 0 && targets[i - 1] == cell) {
            i--;
        }
        while (i < targets.length && targets[i] == cell && taken[i]) {
            i++;
        }
        if (i == targets.length || targets[i] != cell) {
            throw new IllegalArgumentException("the targets on cell " + cell + " are all taken");
        }
        taken[i] = true;
        free--;
        if (i + 1 == targets.length || targets[i + 1] != cell || taken[i + 1]) {
            freeHere[cell >>> 6] &= ~(1L << cell);
        }
    }

    /**
     * Records that {@code bfs}'s current search ran out of cells without meeting a free target: its
     * component holds none. O(cells reached).
     */
    void markDry(LayeredBfs bfs) {
        for (int i = 0; i < bfs.reachedCount(); i++) {
            int c = bfs.reachedCell(i);
            dry[c >>> 6] |= 1L << c;
        }
    }

    /**
     * Records that {@code search}'s last search expanded its start's component without meeting a free
     * target ({@link NearestTargets#exhausted}): the component holds none. O(cells reached).
     */
    void markDry(NearestTargets search) {
        for (int i = 0; i < search.reachedCount(); i++) {
            int c = search.reachedCell(i);
            dry[c >>> 6] |= 1L << c;
        }
    }

    /** Whether a search from {@code cell} is known to meet no free target (see {@link #markDry}). O(1). */
    boolean knownDry(int cell) {
        return (dry[cell >>> 6] & (1L << cell)) != 0;
    }
}
