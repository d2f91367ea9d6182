package org.areaprotection.attack;

import java.util.Arrays;

/**
 * Per target, its BFS distances around the walls (defenders' cells, arrived attackers) to the free
 * attackers, on the bordered grid of an {@link AttackGrid}, kept from one re-matching to the next while
 * the walls stay the same. Each BFS stops once it has reached every free attacker of the target's
 * component ({@link AttackGrid#fieldFrom}), so a kept field knows the cells up to its farthest attacker
 * of then: it is used again only when the walls are unchanged and it knows every free attacker's cell
 * now, otherwise the target gets a new BFS. Either way the distances read are exact.
 *
 * <p>Cost per target and re-matching: O(free attackers) to check a kept field, or one BFS over the
 * target's component up to its farthest free attacker, O(cells). Memory: one int per bordered cell and
 * target, or a single field reused for all when those would not fit {@code maxInts}.
 */
final class TargetFields {
    private final AttackGrid grid;
    private final int[][] fields;
    private final long[] madeAt;        // per target, the wall version its field was made for (0: none)
    private final int[] scratch;        // the one field when they are not kept
    private int[] walls = new int[0];   // sorted walls of the current version
    private int wallCount;
    private int[] next = new int[0];    // walls being listed
    private int nextCount;
    private long version;
    private long searched;
    private long kept;

    /** @param maxInts most ints the kept fields may take; beyond, every field is a new BFS */
    TargetFields(AttackGrid grid, int targets, long maxInts) {
        this.grid = grid;
        boolean keep = (long) targets * grid.paddedCells() <= maxInts;
        this.fields = keep ? new int[targets][] : null;
        this.madeAt = new long[targets];
        this.scratch = keep ? null : new int[grid.paddedCells()];
    }

    /** Starts the list of the walls of this re-matching; add each with {@link #wall}, then call {@link #walled}. */
    void beginWalls() {
        nextCount = 0;
    }

    void wall(int cell) {
        if (nextCount == next.length) {
            next = Arrays.copyOf(next, Math.max(16, 2 * next.length));
        }
        next[nextCount++] = cell;
    }

    /** Closes the list: a new wall version unless the walls are those of the last one. O(w log w). */
    void walled() {
        Arrays.sort(next, 0, nextCount);
        if (version == 0 || !Arrays.equals(next, 0, nextCount, walls, 0, wallCount)) {
            version++;
            int[] swap = walls;
            walls = next;
            wallCount = nextCount;
            next = swap;
        }
    }

    /**
     * The distances of target {@code index} (cell {@code target}, in component {@code component}) for the
     * current walls, exact at least on the cells {@code fromPad[i]} of the free attackers with
     * {@code fromComponent[i] == component}, {@code count} of them. The bordered grid must hold the walls
     * with those cells sought ({@link AttackGrid#prepareWalls}, {@link AttackGrid#seek}).
     */
    int[] distances(int index, int target, int component, int[] fromPad, int[] fromComponent, int k, int count) {
        if (fields == null) {
            grid.fieldFrom(target, scratch, count);
            searched++;
            return scratch;
        }
        int[] f = fields[index];
        if (f != null && madeAt[index] == version && knowsAll(f, component, fromPad, fromComponent, k)) {
            kept++;
            return f;
        }
        if (f == null) {
            f = new int[grid.paddedCells()];
            fields[index] = f;
        }
        grid.fieldFrom(target, f, count);
        madeAt[index] = version;
        searched++;
        return f;
    }

    private static boolean knowsAll(int[] f, int component, int[] fromPad, int[] fromComponent, int k) {
        for (int i = 0; i < k; i++) {
            if (fromComponent[i] == component && !AttackGrid.known(f[fromPad[i]])) {
                return false;
            }
        }
        return true;
    }

    /** Fields made by a BFS so far. */
    long searched() {
        return searched;
    }

    /** Fields used again (walls unchanged, every free attacker known). */
    long kept() {
        return kept;
    }
}
