package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * Multi-stage's learning step compares, for every attacker that moved and every target, the distance
 * from the cell it entered with the one from the cell it left. Read from one field per target, that is
 * a cache line per target and cell, all over a map-sized array each; this keeps per cell a row of its
 * distances to all targets, copied from the fields the first time the cell is asked for, so that the
 * cells attackers pass again (their paths overlap, crowds wait in place) cost one contiguous run.
 *
 * <p>The same comparisons: distances are stored as chars, exact on maps of fewer than 65,535 cells
 * (whose distances are smaller), unreachable as 65,535, above every distance. At most
 * {@link #MAX_CHARS} chars in all (8 MB); cells asked for beyond that get no row and the caller reads
 * the fields. O(targets) time for a row's first use, O(1) after. Not thread-safe; one per run.
 */
final class TargetRows {
    /** The most chars kept in all. */
    static final int MAX_CHARS = 1 << 22;
    private static final int FAR = Character.MAX_VALUE;

    private final TargetDistances dist;
    private final int targets;
    private final int[] rowOf; // cell -> offset of its row, or -1
    private char[] rows;
    private int used;

    /** Whether rows may be kept for {@code map}: every distance must fit below 65,535. */
    static boolean fits(GridMap map) {
        return map.cells() < FAR;
    }

    /**
     * @param targets the number of targets {@code dist} measures to
     * @throws IllegalArgumentException if the map's distances do not fit a char or there are no targets
     */
    TargetRows(GridMap map, TargetDistances dist, int targets) {
        if (!fits(map)) {
            throw new IllegalArgumentException("rows need fewer than " + FAR + " cells, the map has " + map.cells());
        }
        if (targets < 1 || targets > MAX_CHARS) {
            throw new IllegalArgumentException("targets must be in 1.." + MAX_CHARS + ", got " + targets);
        }
        this.dist = dist;
        this.targets = targets;
        this.rowOf = new int[map.cells()];
        Arrays.fill(rowOf, -1);
        this.rows = new char[Math.min(MAX_CHARS / targets, 64) * targets];
    }

    /**
     * The offset in {@link #rows()} of {@code cell}'s row (entry j the distance to target j), copied
     * from the fields on first use; -1 when the budget is spent and the cell has none.
     */
    int row(int cell) {
        int at = rowOf[cell];
        if (at >= 0) {
            return at;
        }
        if ((long) used + targets > MAX_CHARS) {
            return -1;
        }
        if (used + targets > rows.length) {
            rows = Arrays.copyOf(rows, (int) Math.min((long) MAX_CHARS / targets * targets, 2L * rows.length));
        }
        at = used;
        for (int j = 0; j < targets; j++) {
            rows[at + j] = (char) Math.min(FAR, dist.at(j, cell));
        }
        used += targets;
        rowOf[cell] = at;
        return at;
    }

    /** The rows; read it after the {@link #row} calls, which may replace it. */
    char[] rows() {
        return rows;
    }
}
