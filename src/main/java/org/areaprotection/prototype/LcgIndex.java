package org.areaprotection.prototype;

import java.util.Arrays;

/**
 * Position arithmetic on the orbit of {@link java.util.Random}'s generator x -> a x + c (mod 2^48), which
 * has full period 2^48. {@link #advance} jumps n steps; {@link #index} finds a state's position on the
 * orbit from 0 (48 multiply-adds: the low k+1 bits of the state fix the position's low k+1 bits).
 *
 * <p>{@link #clean} answers whether a range of states contains one whose {@code next(31)} value is
 * 2^31 - 2 or 2^31 - 1, the only values for which {@code nextInt(3)} draws again ({@code nextInt(2)}
 * and {@code nextInt(4)} never do). The 2^18 such states are indexed once (about 20 ms, 2 MB) and
 * sorted, so the answer is a binary search. A range without one may be skipped by count.
 */
final class LcgIndex {
    private static final long A = JavaRandom.MULTIPLIER;
    private static final long C = JavaRandom.ADDEND;
    private static final long MASK = JavaRandom.MASK;
    /** Jump tables: applying the step 2^k times is x -> MUL[k] x + ADD[k]. */
    private static final long[] MUL = new long[48];
    private static final long[] ADD = new long[48];
    /** States whose next(31) is at least 2^31 - 2 start here. */
    private static final long FIRST_BAD = ((1L << 31) - 2) << 17;

    static {
        long m = A;
        long c = C;
        for (int k = 0; k < 48; k++) {
            MUL[k] = m;
            ADD[k] = c;
            c = (m * c + c) & MASK;
            m = (m * m) & MASK;
        }
    }

    private LcgIndex() {
    }

    /** The state {@code steps} steps after {@code state}. */
    static long advance(long state, long steps) {
        long s = state & MASK;
        long n = steps & MASK;
        for (int k = 0; n != 0; k++, n >>>= 1) {
            if ((n & 1) != 0) {
                s = (MUL[k] * s + ADD[k]) & MASK;
            }
        }
        return s;
    }

    /** The position of {@code state} on the orbit that starts at 0. */
    static long index(long state) {
        long s = state & MASK;
        long x = 0;
        long r = 0;
        for (int k = 0; k < 48; k++) {
            if (((x ^ s) >>> k & 1) != 0) {
                x = (MUL[k] * x + ADD[k]) & MASK;
                r |= 1L << k;
            }
        }
        return r;
    }

    private static final class Bad {
        static final long[] POSITIONS = positions();

        private static long[] positions() {
            int n = (int) ((1L << 48) - FIRST_BAD);
            long[] p = new long[n];
            for (int i = 0; i < n; i++) {
                p[i] = index(FIRST_BAD + i);
            }
            Arrays.sort(p);
            return p;
        }
    }

    /**
     * True when none of the {@code steps} states after {@code state} would make {@code nextInt(3)} draw
     * twice; then skipping {@code steps} raw steps equals drawing any mix of {@code nextInt(2..4)}.
     */
    static boolean clean(long state, long steps) {
        if (steps <= 0) {
            return true;
        }
        if (steps >= (1L << 47)) {
            return false;
        }
        long[] bad = Bad.POSITIONS;
        long from = index(state) + 1;
        long to = from + steps - 1;
        if (to <= MASK) {
            return !anyIn(bad, from, to);
        }
        return !anyIn(bad, from, MASK) && !anyIn(bad, 0, to & MASK);
    }

    private static boolean anyIn(long[] sorted, long from, long to) {
        int i = Arrays.binarySearch(sorted, from);
        if (i >= 0) {
            return true;
        }
        int ins = -i - 1;
        return ins < sorted.length && sorted[ins] <= to;
    }
}
