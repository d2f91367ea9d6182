package org.areaprotection.prototype;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigInteger;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class JavaRandomTest {
    @Test
    void drawsWhatJavaUtilRandomDraws() {
        for (long seed : new long[] {1, 10, 100, 111, -5, 123456789L}) {
            Random jdk = new Random(seed);
            JavaRandom ours = new JavaRandom(seed);
            for (int i = 0; i < 10_000; i++) {
                int bound = 1 + i % 7;
                assertEquals(jdk.nextInt(bound), ours.nextInt(bound), "seed " + seed + " draw " + i);
            }
        }
    }

    @Test
    void shufflesAsCollectionsShuffle() {
        Random jdk = new Random(1);
        JavaRandom ours = new JavaRandom(1);
        for (int len = 0; len < 40; len++) {
            List<Integer> list = new ArrayList<>();
            int[] a = new int[len];
            for (int i = 0; i < len; i++) {
                list.add(i * 3);
                a[i] = i * 3;
            }
            Collections.shuffle(list, jdk);
            ours.shuffle(a, len);
            for (int i = 0; i < len; i++) {
                assertEquals(list.get(i), a[i], "length " + len + " position " + i);
            }
        }
    }

    @Test
    void skipEqualsThatManyDraws() {
        JavaRandom stepped = new JavaRandom(42);
        JavaRandom jumped = new JavaRandom(42);
        for (int i = 0; i < 12_345; i++) {
            stepped.next(31);
        }
        jumped.skip(12_345);
        assertEquals(stepped.state(), jumped.state());
        assertEquals(0, LcgIndex.index(0));
        assertEquals(12_345, LcgIndex.index(LcgIndex.advance(0, 12_345)));
        long s = new JavaRandom(7).state();
        assertEquals(LcgIndex.index(s) + 999_999_999L & JavaRandom.MASK, LcgIndex.index(LcgIndex.advance(s, 999_999_999L)));
    }

    /** The state just before one whose next(31) is 2^31 - 1, where nextInt(3) draws a second value. */
    private static long beforeRejection() {
        long bad = ((1L << 31) - 1) << 17;
        BigInteger mod = BigInteger.ONE.shiftLeft(48);
        BigInteger inverse = BigInteger.valueOf(JavaRandom.MULTIPLIER).modInverse(mod);
        return BigInteger.valueOf(bad - JavaRandom.ADDEND).multiply(inverse).mod(mod).longValue();
    }

    @Test
    void cleanFindsTheStatesWhereNextIntThreeRejects() {
        long before = beforeRejection();
        JavaRandom r = new JavaRandom(0);
        r.restore(before);
        long first = r.state();
        r.nextInt(3);
        // two raw steps: the rejected value and its replacement
        assertEquals(LcgIndex.advance(first, 2), r.state());
        long earlier = LcgIndex.advance(before, -1000L & JavaRandom.MASK);
        assertFalse(LcgIndex.clean(earlier, 1001), "range ending on the rejecting state");
        assertTrue(LcgIndex.clean(earlier, 999), "range ending just before it");
        assertFalse(LcgIndex.clean(before, 1));
        // the JDK's generator at the same state (its constructor scrambles with the multiplier) draws the same
        Random jdk = new Random(before ^ JavaRandom.MULTIPLIER);
        JavaRandom ours = new JavaRandom(0);
        ours.restore(before);
        for (int i = 0; i < 5; i++) {
            assertEquals(jdk.nextInt(3), ours.nextInt(3));
        }
        assertTrue(LcgIndex.clean(LcgIndex.advance(before, 1), 1000));
    }
}
