package org.areaprotection.assignment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class MinCostAssignmentTest {
    /**
     * The textbook Hungarian method (e-maxx's, every column updated after every step), the oracle:
     * MinCostAssignment must give its assignment exactly, ties included, since the attackers' re-matching
     * and the bottleneck strategy's results depend on which of equal-cost assignments comes out.
     */
    private static int[] textbook(long[] cost, int rows, int columns) {
        long inf = Long.MAX_VALUE / 4;
        long[] u = new long[rows + 1];
        long[] v = new long[columns + 1];
        int[] p = new int[columns + 1];
        int[] way = new int[columns + 1];
        for (int i = 1; i <= rows; i++) {
            p[0] = i;
            int j0 = 0;
            long[] minv = new long[columns + 1];
            Arrays.fill(minv, inf);
            boolean[] used = new boolean[columns + 1];
            do {
                used[j0] = true;
                int i0 = p[j0];
                long delta = inf;
                int j1 = 0;
                for (int j = 1; j <= columns; j++) {
                    if (!used[j]) {
                        long cur = cost[(i0 - 1) * columns + j - 1] - u[i0] - v[j];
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
        int[] out = new int[rows];
        for (int j = 1; j <= columns; j++) {
            if (p[j] != 0) {
                out[p[j] - 1] = j - 1;
            }
        }
        return out;
    }

    @Test
    void sameAssignmentAsTheTextbookTieForTie() {
        SplittableRandom rng = new SplittableRandom(17);
        MinCostAssignment solver = new MinCostAssignment(); // one solver: its reused buffers are tested too
        for (int round = 0; round < 3000; round++) {
            int rows = 1 + rng.nextInt(round < 2000 ? 12 : 60);
            int columns = rows + (rng.nextBoolean() ? 0 : rng.nextInt(8));
            int range = 1 + rng.nextInt(round % 3 == 0 ? 3 : 200); // few values: many ties
            long[] cost = new long[rows * columns];
            for (int c = 0; c < cost.length; c++) {
                cost[c] = rng.nextInt(100) < 5 ? (1L << 50) + rng.nextInt(range) : rng.nextInt(range);
            }
            int[] got = new int[rows];
            solver.solve(cost, rows, columns, got);
            assertArrayEquals(textbook(cost, rows, columns), got, "round " + round + ": " + rows + " x " + columns);
        }
    }

    @Test
    void findsTheLeastSum() {
        // 3 x 3: the optimum 1 + 2 + 3 = 6 lies on the anti-diagonal
        long[] cost = {9, 9, 1, 9, 2, 9, 3, 9, 9};
        int[] out = new int[3];
        new MinCostAssignment().solve(cost, 3, 3, out);
        assertArrayEquals(new int[] {2, 1, 0}, out);
        // more columns than rows: row 1 can only be cheap in column 0, so row 0 takes column 1 (sum 2)
        long[] wide = {5, 1, 7, 2, 1, 9, 9, 9};
        int[] two = new int[2];
        new MinCostAssignment().solve(wide, 2, 4, two);
        assertArrayEquals(new int[] {1, 0}, two);
    }

    @Test
    void rejectsMoreRowsThanColumns() {
        assertThrows(IllegalArgumentException.class, () -> new MinCostAssignment().solve(new long[6], 3, 2, new int[3]));
    }
}
