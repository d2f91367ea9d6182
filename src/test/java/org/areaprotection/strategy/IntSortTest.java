package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class IntSortTest {
    @Test
    void sortsStablyByTheComparator() {
        SplittableRandom rng = new SplittableRandom(3);
        for (int n : new int[] {0, 1, 2, 15, 16, 17, 100, 1000, 4097}) {
            int[] key = new int[n];
            int[] a = new int[n];
            for (int i = 0; i < n; i++) {
                key[i] = rng.nextInt(20);
                a[i] = i;
            }
            IntSort.sort(a, n, (x, y) -> Integer.compare(key[x], key[y]));
            for (int i = 1; i < n; i++) {
                assertTrue(key[a[i - 1]] < key[a[i]] || (key[a[i - 1]] == key[a[i]] && a[i - 1] < a[i]), "n=" + n + " at " + i);
            }
            int[] copy = a.clone();
            Arrays.sort(copy);
            int[] ids = new int[n];
            Arrays.setAll(ids, i -> i);
            assertArrayEquals(ids, copy, "a permutation");
        }
    }
}
