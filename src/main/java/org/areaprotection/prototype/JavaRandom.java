package org.areaprotection.prototype;

/**
 * The generator of {@link java.util.Random}, bit for bit (same seed scrambling, same 48-bit linear
 * congruential step, same {@code nextInt(bound)} with its rejection loop), with two things the JDK class
 * lacks: its state can be read and restored, and it can jump ahead by n steps in O(log n).
 *
 * <p>The jump is what makes the prototype's habit of shuffling every neighbour list affordable: a BFS on
 * the static grid draws a number of values that depends only on the cells it visits, not on their order,
 * except when a {@code nextInt(3)} hits its rejection case (two raw values in 2^31, see
 * {@link LcgIndex#clean}). Callers jump only after checking that no state in the range is one of those.
 */
final class JavaRandom {
    static final long MULTIPLIER = 0x5DEECE66DL;
    static final long ADDEND = 0xBL;
    static final long MASK = (1L << 48) - 1;

    private long seed;

    /** The generator {@code new java.util.Random(seed)} would be. */
    JavaRandom(long seed) {
        this.seed = (seed ^ MULTIPLIER) & MASK;
    }

    /** The raw 48-bit state. */
    long state() {
        return seed;
    }

    void restore(long state) {
        this.seed = state & MASK;
    }

    int next(int bits) {
        seed = (seed * MULTIPLIER + ADDEND) & MASK;
        return (int) (seed >>> (48 - bits));
    }

    /** As {@link java.util.Random#nextInt(int)}; {@code bound} must be positive (not checked: internal). */
    int nextInt(int bound) {
        int r = next(31);
        int m = bound - 1;
        if ((bound & m) == 0) {
            return (int) ((bound * (long) r) >> 31);
        }
        if (bound == 3) {
            // the shuffles' common case: u % 3 by multiplication (u is 31 bits); same rejection rule
            for (int u = r; ; u = next(31)) {
                r = u - 3 * (int) ((u * 0xAAAAAAABL) >>> 33);
                if (u - r + 2 >= 0) {
                    return r;
                }
            }
        }
        for (int u = r; u - (r = u % bound) + m < 0; u = next(31)) {
            // rejection: u fell into the incomplete last block
        }
        return r;
    }

    /** As {@code Collections.shuffle} on a list holding {@code a[0..len)}: the same swaps, the same draws. */
    void shuffle(int[] a, int len) {
        for (int i = len; i > 1; i--) {
            int j = nextInt(i);
            int t = a[i - 1];
            a[i - 1] = a[j];
            a[j] = t;
        }
    }

    /** Advances the state by {@code steps} raw steps (the effect of that many {@code next} calls), O(log steps). */
    void skip(long steps) {
        seed = LcgIndex.advance(seed, steps);
    }

    /** Values drawn by shuffling a list of {@code size} elements: one {@code nextInt} per swap. */
    static int shuffleDraws(int size) {
        return size > 1 ? size - 1 : 0;
    }
}
