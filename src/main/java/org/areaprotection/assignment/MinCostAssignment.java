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
    private boolean[] used = new boolean[0];

    /**
     * Solves the assignment.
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
            Arrays.fill(minv, 0, columns + 1, inf);
            Arrays.fill(used, 0, columns + 1, false);
            do {
                used[j0] = true;
                int i0 = p[j0];
                long delta = inf;
                int j1 = 0;
                int base = (i0 - 1) * columns;
                for (int j = 1; j <= columns; j++) {
                    if (!used[j]) {
                        long cur = cost[base + j - 1] - u[i0] - v[j];
                        if (cur < minv[j]) {
                            minv[j] = cur;
                            way[j] = j0;
                        }
                        if (minv[j] < delta) {
                            delta = minv[j];
                            j1 = j;
                        }
                    }
                }
                for (int j = 0; j <= columns; j++) {
                    if (used[j]) {
                        u[p[j]] += delta;
                        v[j] -= delta;
                    } else {
                        minv[j] -= delta;
                    }
                }
                j0 = j1;
            } while (p[j0] != 0);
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
            used = new boolean[columns + 1];
        }
    }
}
