package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.assignment.MinCostAssignment;

/**
 * Bottleneck assignment: match rows (cells to man) to columns (defenders) so that as many rows as
 * possible are matched; among such matchings, the largest cost used is as small as possible (the latest
 * arrival is as early as possible); and when every row is matched, the sum of the costs is the
 * smallest among those (nobody walks further than needed). Binary search on the threshold over the
 * distinct costs, with Hopcroft-Karp for the maximum matching at each threshold, O(E sqrt(V) log E);
 * then the Hungarian algorithm on the pairs within the threshold, O(rows^2 cols), skipped (keeping the
 * Hopcroft-Karp matching) above {@value #HUNGARIAN_LIMIT} elementary steps.
 *
 * <p>Costs are non-negative ints; {@link #NONE} marks a pair that may not be matched. Each row tries its
 * columns cheapest first (ties to the lower column), so the result is deterministic.
 */
final class BottleneckMatching {
    /** Cost of a forbidden pair. */
    static final int NONE = Integer.MAX_VALUE;
    static final long HUNGARIAN_LIMIT = 200_000_000L;

    private final int[][] cost;
    private final int rows;
    private final int cols;
    private final int[][] order;
    private final int[] matchRow;
    private final int[] matchCol;
    private final int[] layer;
    private final int[] queue;

    private BottleneckMatching(int[][] cost, int cols) {
        this.cost = cost;
        this.rows = cost.length;
        this.cols = cols;
        this.order = new int[rows][];
        for (int r = 0; r < rows; r++) {
            if (cost[r].length != cols) {
                throw new IllegalArgumentException("row " + r + " has " + cost[r].length + " costs for " + cols + " columns");
            }
            int[] row = cost[r];
            long[] keyed = new long[cols];
            int n = 0;
            for (int c = 0; c < cols; c++) {
                if (row[c] < 0) {
                    throw new IllegalArgumentException("negative cost " + row[c] + " at (" + r + ", " + c + ")");
                }
                if (row[c] != NONE) {
                    keyed[n++] = ((long) row[c] << 32) | c;
                }
            }
            Arrays.sort(keyed, 0, n);
            order[r] = new int[n];
            for (int i = 0; i < n; i++) {
                order[r][i] = (int) keyed[i];
            }
        }
        this.matchRow = new int[rows];
        this.matchCol = new int[cols];
        this.layer = new int[rows];
        this.queue = new int[rows];
    }

    /**
     * @param cost {@code cost[row][col]}, {@link #NONE} for a forbidden pair; every row of length {@code cols}
     * @return for each row its column, or -1 when the row stays unmatched
     */
    static int[] assign(int[][] cost, int cols) {
        BottleneckMatching m = new BottleneckMatching(cost, cols);
        int rows = cost.length;
        int total = 0;
        for (int[] o : m.order) {
            total += o.length;
        }
        int[] values = new int[total];
        int n = 0;
        for (int r = 0; r < rows; r++) {
            for (int c : m.order[r]) {
                values[n++] = cost[r][c];
            }
        }
        Arrays.sort(values);
        int distinct = 0;
        for (int i = 0; i < n; i++) {
            if (distinct == 0 || values[distinct - 1] != values[i]) {
                values[distinct++] = values[i];
            }
        }
        if (distinct == 0) {
            int[] none = new int[rows];
            Arrays.fill(none, -1);
            return none;
        }
        int best = m.maxMatching(values[distinct - 1]);
        int lo = 0;
        int hi = distinct - 1;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (m.maxMatching(values[mid]) == best) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        m.maxMatching(values[lo]);
        if (best == rows && (long) rows * rows * cols <= HUNGARIAN_LIMIT) {
            return m.minimumSum(values[lo]);
        }
        return m.matchRow.clone();
    }

    /**
     * Hungarian algorithm (shortest augmenting paths with potentials) for a perfect matching of the rows
     * of least total cost over the pairs of cost at most {@code limit}; one exists (Hopcroft-Karp found
     * it). Forbidden pairs cost more than any sum of allowed ones, so they are never used.
     */
    private int[] minimumSum(int limit) {
        long forbidden = 1L << 50;
        long[] flat = new long[rows * cols];
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                flat[r * cols + c] = cost[r][c] <= limit ? cost[r][c] : forbidden;
            }
        }
        int[] result = new int[rows];
        Arrays.fill(result, -1);
        new MinCostAssignment().solve(flat, rows, cols, result);
        for (int r = 0; r < rows; r++) {
            if (result[r] < 0 || cost[r][result[r]] > limit) {
                throw new IllegalStateException("Hungarian matching left row " + r + " without an allowed pair");
            }
        }
        return result;
    }

    /** Hopcroft-Karp over the pairs of cost at most {@code limit}; leaves the matching in matchRow. */
    private int maxMatching(int limit) {
        Arrays.fill(matchRow, -1);
        Arrays.fill(matchCol, -1);
        int size = 0;
        while (layers(limit)) {
            for (int r = 0; r < rows; r++) {
                if (matchRow[r] < 0 && augment(r, limit)) {
                    size++;
                }
            }
        }
        return size;
    }

    private boolean layers(int limit) {
        int head = 0;
        int tail = 0;
        for (int r = 0; r < rows; r++) {
            if (matchRow[r] < 0) {
                layer[r] = 0;
                queue[tail++] = r;
            } else {
                layer[r] = Integer.MAX_VALUE;
            }
        }
        boolean free = false;
        while (head < tail) {
            int r = queue[head++];
            for (int c : order[r]) {
                if (cost[r][c] > limit) {
                    break;
                }
                int r2 = matchCol[c];
                if (r2 < 0) {
                    free = true;
                } else if (layer[r2] == Integer.MAX_VALUE) {
                    layer[r2] = layer[r] + 1;
                    queue[tail++] = r2;
                }
            }
        }
        return free;
    }

    private boolean augment(int r, int limit) {
        for (int c : order[r]) {
            if (cost[r][c] > limit) {
                break;
            }
            int r2 = matchCol[c];
            if (r2 < 0 || (layer[r2] == layer[r] + 1 && augment(r2, limit))) {
                matchRow[r] = c;
                matchCol[c] = r;
                return true;
            }
        }
        layer[r] = Integer.MAX_VALUE;
        return false;
    }
}
