package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** Bottleneck assignment against brute force: most rows matched, then the smallest maximum, then the smallest sum. */
class BottleneckMatchingTest {
    private static final int NONE = BottleneckMatching.NONE;

    /** {best matched count, best max among those, best sum among those} by trying every assignment. */
    private static long[] brute(int[][] cost, int cols) {
        long[] best = {-1, Long.MAX_VALUE, Long.MAX_VALUE};
        search(cost, cols, 0, new boolean[cols], 0, 0, 0, best);
        return best;
    }

    private static void search(int[][] cost, int cols, int r, boolean[] used, int matched, long max, long sum, long[] best) {
        if (r == cost.length) {
            boolean better = matched > best[0] || (matched == best[0] && (max < best[1] || (max == best[1] && sum < best[2])));
            if (better) {
                best[0] = matched;
                best[1] = max;
                best[2] = sum;
            }
            return;
        }
        search(cost, cols, r + 1, used, matched, max, sum, best); // row r unmatched
        for (int c = 0; c < cols; c++) {
            if (!used[c] && cost[r][c] != NONE) {
                used[c] = true;
                search(cost, cols, r + 1, used, matched + 1, Math.max(max, cost[r][c]), sum + cost[r][c], best);
                used[c] = false;
            }
        }
    }

    @Test
    void matchesBruteForceOnRandomMatrices() {
        SplittableRandom rng = new SplittableRandom(3);
        int full = 0;
        for (int round = 0; round < 400; round++) {
            int rows = 1 + rng.nextInt(5);
            int cols = 1 + rng.nextInt(6);
            int[][] cost = new int[rows][cols];
            for (int[] row : cost) {
                for (int c = 0; c < cols; c++) {
                    row[c] = rng.nextInt(100) < 25 ? NONE : rng.nextInt(8);
                }
            }
            int[] m = BottleneckMatching.assign(cost, cols);
            boolean[] used = new boolean[cols];
            int matched = 0;
            long max = 0;
            long sum = 0;
            for (int r = 0; r < rows; r++) {
                if (m[r] >= 0) {
                    assertTrue(!used[m[r]], "column used twice");
                    used[m[r]] = true;
                    assertTrue(cost[r][m[r]] != NONE, "forbidden pair used");
                    matched++;
                    max = Math.max(max, cost[r][m[r]]);
                    sum += cost[r][m[r]];
                }
            }
            long[] best = brute(cost, cols);
            assertEquals(best[0], matched, "round " + round);
            assertEquals(best[1], max, "round " + round);
            if (matched == rows) {
                assertEquals(best[2], sum, "round " + round);
                full++;
            }
        }
        assertTrue(full > 100, "too few complete matchings: " + full);
    }

    @Test
    void theLatestArrivalComesFirstThenTheTotal() {
        // Row 0 can take column 0 (cost 1) or column 1 (cost 5); row 1 only column 0 (cost 4).
        // Greedy by row would give row 0 column 0 and leave row 1 unmatched.
        int[][] cost = {{1, 5}, {4, NONE}};
        assertArrayEquals(new int[] {1, 0}, BottleneckMatching.assign(cost, 2));
        // Both matchings have maximum 6 here; the one of smaller sum wins: row 0 -> 1, row 1 -> 0 (6 + 1, not 6 + 6).
        int[][] tie = {{6, 6}, {1, 6}};
        assertArrayEquals(new int[] {1, 0}, BottleneckMatching.assign(tie, 2));
    }
}
