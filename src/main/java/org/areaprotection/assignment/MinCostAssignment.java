package org.areaprotection.assignment;

import java.util.Arrays;

/**
 * An exact minimum-cost assignment of {@code rows} to distinct columns ({@code rows <= columns}): the
 * Hungarian method with potentials (Kuhn-Munkres, shortest augmenting paths), O(rows^2 x columns) time.
 * Costs are a row-major {@code long} matrix; buffers grow once and are reused, so repeated solves
 * allocate nothing. Not thread-safe. The one Hungarian method of the project: the attackers' re-matching
 * ({@code attack.ReassignAttack}) and the bottleneck strategy's least-sum matching use it. Public for
 * those packages only: {@code assignment} is not exported.
 */
public final class MinCostAssignment {
    private long[] u = new long[0];
    private long[] v = new long[0];
    private long[] minv = new long[0];
    private int[] p = new int[0];
    private int[] way = new int[0];
    private int[] unreached = new int[0];     // the columns a row's search has not reached, any order
    private int[] reachedColumn = new int[0]; // the reached ones, and the offset when each was reached
    private long[] reachedAt = new long[0];

    /**
     * Solves the assignment.
     *
     * <p>The textbook loop updates every column's potential or slack after each step of a row's search;
     * here the slacks of the columns not yet reached are kept offset by the sum of the steps so far, and
     * the potentials of the reached ones are settled once at the end of the row, and only the columns
     * not yet reached are scanned. The values compared are the textbook's, exactly (integers), and ties
     * go to the lowest column as in its increasing scan, so the assignment is the same, tie for tie
     * (MinCostAssignmentTest compares the two on random matrices full of ties).
     *
     * @param cost    {@code cost[r * columns + c]}, each below 2^61 so sums cannot overflow
     * @param out     receives the column of each row (length at least rows)
     * @throws IllegalArgumentException when rows exceed columns or the matrix is too short
     */
    public void solve(long[] cost, int rows, int columns, int[] out) {
        if (rows > columns || rows < 0 || cost.length < (long) rows * columns || out.length < rows) {
            throw new IllegalArgumentException("assignment of " + rows + " rows to " + columns + " columns");
        }
        ensure(rows, columns);
        final long inf = Long.MAX_VALUE / 4;
        Arrays.fill(u, 0, rows + 1, 0);
        Arrays.fill(v, 0, columns + 1, 0);
        Arrays.fill(p, 0, columns + 1, 0);
        for (int i = 1; i <= rows; i++) {
            p[0] = i;
            int j0 = 0;
            // minv[j] holds the textbook's slack plus the steps so far (offset), for unreached columns
            Arrays.fill(minv, 0, columns + 1, inf);
            int open = columns;
            for (int j = 1; j <= columns; j++) {
                unreached[j - 1] = j;
            }
            int reached = 0;
            reachedColumn[reached] = 0;
            reachedAt[reached++] = 0;
            long offset = 0;
            do {
                int i0 = p[j0];
                long ui0 = u[i0];
                long best = Long.MAX_VALUE;
                int j1 = 0;
                int at = -1;
                int base = (i0 - 1) * columns - 1;
                for (int x = 0; x < open; x++) {
                    int j = unreached[x];
                    long cur = cost[base + j] - ui0 - v[j] + offset;
                    long m = minv[j];
                    if (cur < m) {
                        minv[j] = cur;
                        way[j] = j0;
                        m = cur;
                    }
                    if (m < best || (m == best && j < j1)) {
                        best = m;
                        j1 = j;
                        at = x;
                    }
                }
                offset = best; // the step is best - offset: every reached column's potential moves by it
                unreached[at] = unreached[--open];
                j0 = j1;
                if (p[j0] != 0) {
                    reachedColumn[reached] = j0;
                    reachedAt[reached++] = offset;
                }
            } while (p[j0] != 0);
            for (int r = 0; r < reached; r++) {
                int j = reachedColumn[r];
                long moved = offset - reachedAt[r];
                u[p[j]] += moved;
                v[j] -= moved;
            }
            do {
                int j1 = way[j0];
                p[j0] = p[j1];
                j0 = j1;
            } while (j0 != 0);
        }
        for (int j = 1; j <= columns; j++) {
            if (p[j] != 0) {
                out[p[j] - 1] = j - 1;
            }
        }
    }

    private void ensure(int rows, int columns) {
        if (u.length < rows + 1) {
            u = new long[rows + 1];
        }
        if (v.length < columns + 1) {
            v = new long[columns + 1];
            minv = new long[columns + 1];
            p = new int[columns + 1];
            way = new int[columns + 1];
            unreached = new int[columns];
            reachedColumn = new int[columns + 1];
            reachedAt = new long[columns + 1];
        }
    }
}
