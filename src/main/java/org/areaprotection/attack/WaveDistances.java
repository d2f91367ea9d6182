package org.areaprotection.attack;

/**
 * The distances from many sources at once to a few sought cells around the walls of an {@link AttackGrid}:
 * a bit-parallel BFS, 64 sources per word. Each cell of the bordered grid holds, per word, the set of
 * sources that have reached it; one level is one sweep over the grid, a cell taking its neighbours' sets
 * (when it is open), so the level at which a source's bit first appears at a sought cell is that source's
 * BFS distance to it. It replaces one BFS per source: a plain BFS does a few branchy, queue-bound
 * operations per cell and source; a sweep does a few branch-free ones per cell and 64 sources, in a loop
 * the JIT vectorises.
 *
 * <p>It stops once every sought cell holds every source of its component (the only ones that can reach
 * it); a word's sweeps stop once no sought cell waits for a bit of it. Cost: {@code words x cells} per
 * level up to the largest distance wanted, plus {@code sought x sources} to record them; no allocation
 * once the buffers have grown to the largest call. Not thread-safe.
 */
final class WaveDistances {
    private final AttackGrid grid;
    private final int padded;
    private final int stride;
    private final int rows;
    private long[][] now = new long[0][];  // per word: the sources (bits) that have reached each padded cell
    private long[][] next = new long[0][];
    // per word, per row of the bordered grid: the columns between which the row changed at the last level
    // (first and last changed column; first > last when nothing changed), and at this one
    private int[][] changedFirst = new int[0][];
    private int[][] changedLast = new int[0][];
    private int[][] changingFirst = new int[0][];
    private int[][] changingLast = new int[0][];
    private long[] waiting = new long[0];  // sought x words: the bits that are still to arrive there
    private int[] soughtPad = new int[0];
    private int[] wordWaiting = new int[0]; // per word: sought cells still waiting for one of its bits

    WaveDistances(AttackGrid grid) {
        this.grid = grid;
        this.padded = grid.paddedCells();
        this.stride = grid.stride();
        this.rows = padded / stride;
    }

    /**
     * Fills {@code out[i x sourceCount + j]} with the distance around the walls from {@code sources[j]} to
     * {@code sought[i]}, or {@link AttackGrid#UNREACHABLE} when they lie in different components. Call after
     * {@link AttackGrid#prepareWalls} and {@link AttackGrid#labelComponents}; every source and sought cell
     * must be open (not an obstacle nor a wall), which is checked.
     */
    void distances(int[] sources, int sourceCount, int[] sought, int soughtCount, int[] out) {
        if (sourceCount < 0 || soughtCount < 0 || sourceCount > sources.length || soughtCount > sought.length
                || out.length < (long) sourceCount * soughtCount) {
            throw new IllegalArgumentException("bad counts: " + sourceCount + " sources, " + soughtCount + " sought, out of " + out.length);
        }
        int words = (sourceCount + 63) >>> 6;
        grow(words, soughtCount);
        for (int w = 0; w < words; w++) {
            java.util.Arrays.fill(now[w], 0L);
            java.util.Arrays.fill(next[w], 0L);
            java.util.Arrays.fill(changedFirst[w], Integer.MAX_VALUE);
            java.util.Arrays.fill(changedLast[w], -1);
            wordWaiting[w] = 0;
        }
        for (int j = 0; j < sourceCount; j++) {
            int p = grid.pad(openCell(sources[j]));
            now[j >>> 6][p] |= 1L << j;
            int r = p / stride;
            int column = p - r * stride;
            changedFirst[j >>> 6][r] = Math.min(changedFirst[j >>> 6][r], column);
            changedLast[j >>> 6][r] = Math.max(changedLast[j >>> 6][r], column);
        }
        java.util.Arrays.fill(out, 0, sourceCount * soughtCount, AttackGrid.UNREACHABLE);
        for (int i = 0; i < soughtCount; i++) {
            int in = grid.component(openCell(sought[i]));
            soughtPad[i] = grid.pad(sought[i]);
            for (int w = 0; w < words; w++) {
                waiting[i * words + w] = 0;
            }
            for (int j = 0; j < sourceCount; j++) {
                if (grid.component(sources[j]) == in) {
                    waiting[i * words + (j >>> 6)] |= 1L << j;
                }
            }
            for (int w = 0; w < words; w++) {
                wordWaiting[w] += waiting[i * words + w] != 0 ? 1 : 0;
            }
        }
        long[] open = grid.openMask();
        int left = record(0, words, soughtCount, sourceCount, out);
        for (int level = 1; left > 0; level++) {
            if (level > padded) {
                throw new IllegalStateException("a source never reached a sought cell of its component");
            }
            for (int w = 0; w < words; w++) {
                if (wordWaiting[w] > 0) {
                    sweep(now[w], next[w], open, changedFirst[w], changedLast[w], changingFirst[w], changingLast[w]);
                    long[] swap = now[w];
                    now[w] = next[w];
                    next[w] = swap;
                    int[] flip = changedFirst[w];
                    changedFirst[w] = changingFirst[w];
                    changingFirst[w] = flip;
                    flip = changedLast[w];
                    changedLast[w] = changingLast[w];
                    changingLast[w] = flip;
                }
            }
            left = record(level, words, soughtCount, sourceCount, out);
        }
    }

    /**
     * One BFS level for 64 sources: a cell holds what it held and, when open, what its neighbours held.
     * A cell none of whose five cells (it and its four neighbours) changed at the last level is the same
     * as at the last level, which {@code to} (the level before that) already holds for it: it is skipped.
     * Per row only the columns from one left of the first to one right of the last column changed at the
     * last level in it or the rows above and below are swept, so the rows the waves have passed or not
     * reached, and the parts of a row on either side of the fronts, cost nothing; then the row's changed
     * span is found from both ends of the swept one. The border columns are walls, never set, never swept.
     */
    private void sweep(long[] from, long[] to, long[] open, int[] changedFirst, int[] changedLast,
            int[] changingFirst, int[] changingLast) {
        int s = stride;
        for (int r = 1; r < rows - 1; r++) {
            int first = Math.min(changedFirst[r - 1], Math.min(changedFirst[r], changedFirst[r + 1])) - 1;
            int last = Math.max(changedLast[r - 1], Math.max(changedLast[r], changedLast[r + 1])) + 1;
            first = Math.max(first, 1);
            last = Math.min(last, s - 2);
            int movedFirst = Integer.MAX_VALUE;
            int movedLast = -1;
            if (first <= last) {
                long diff = 0;
                int row = r * s;
                for (int c = row + first, end = row + last + 1; c < end; c++) {
                    long was = from[c];
                    long v = was | ((from[c - 1] | from[c + 1] | from[c - s] | from[c + s]) & open[c]);
                    to[c] = v;
                    diff |= v ^ was;
                }
                if (diff != 0) {
                    int a = row + first;
                    while (to[a] == from[a]) {
                        a++;
                    }
                    int b = row + last;
                    while (to[b] == from[b]) {
                        b--;
                    }
                    movedFirst = a - row;
                    movedLast = b - row;
                }
            }
            changingFirst[r] = movedFirst;
            changingLast[r] = movedLast;
        }
    }

    /** Writes {@code level} for the bits newly arrived at sought cells; the number of words still waited for. */
    private int record(int level, int words, int soughtCount, int sourceCount, int[] out) {
        int left = 0;
        for (int w = 0; w < words; w++) {
            if (wordWaiting[w] == 0) {
                continue;
            }
            long[] at = now[w];
            for (int i = 0; i < soughtCount; i++) {
                long wait = waiting[i * words + w];
                long arrived = at[soughtPad[i]] & wait;
                if (arrived != 0) {
                    wait &= ~arrived;
                    waiting[i * words + w] = wait;
                    wordWaiting[w] -= wait == 0 ? 1 : 0;
                    int row = i * sourceCount + (w << 6);
                    for (long bits = arrived; bits != 0; bits &= bits - 1) {
                        out[row + Long.numberOfTrailingZeros(bits)] = level;
                    }
                }
            }
            left += wordWaiting[w] > 0 ? 1 : 0;
        }
        return left;
    }

    private int openCell(int cell) {
        if (grid.component(cell) < 0) {
            throw new IllegalArgumentException("cell " + cell + " is an obstacle or a wall");
        }
        return cell;
    }

    private void grow(int words, int soughtCount) {
        if (now.length < words) {
            long[][] n = java.util.Arrays.copyOf(now, words);
            long[][] x = java.util.Arrays.copyOf(next, words);
            for (int w = now.length; w < words; w++) {
                n[w] = new long[padded];
                x[w] = new long[padded];
            }
            now = n;
            next = x;
            changedFirst = new int[words][rows];
            changedLast = new int[words][rows];
            changingFirst = new int[words][rows];
            changingLast = new int[words][rows];
            wordWaiting = new int[words];
        }
        if (waiting.length < (long) soughtCount * words) {
            waiting = new long[soughtCount * words];
        }
        if (soughtPad.length < soughtCount) {
            soughtPad = new int[soughtCount];
        }
    }
}
