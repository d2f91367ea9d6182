package org.areaprotection.grid;

import java.util.Arrays;

/**
 * A binary min-heap of (long key, int value) pairs in two primitive arrays: the open list of the
 * searches (A* and the lazy distances), which pack f and h into the key. No object per entry; the arrays
 * grow by doubling and are kept, so a reused heap allocates nothing.
 *
 * <p>Order: smallest key first; equal keys leave in the heap's own order (a fixed rule of its sift
 * operations, so searches stay deterministic, but not first-in first-out).
 */
public final class LongIntHeap {
    private long[] keys;
    private int[] values;
    private int size;

    /** @param capacity initial room (at least 1) */
    public LongIntHeap(int capacity) {
        if (capacity < 1) {
            throw new IllegalArgumentException("capacity must be positive, got " + capacity);
        }
        keys = new long[capacity];
        values = new int[capacity];
    }

    public int size() {
        return size;
    }

    /** Entries the heap holds before it must grow. */
    public int capacity() {
        return keys.length;
    }

    /**
     * The smallest key, without removing its entry. O(1).
     *
     * @throws IllegalStateException if the heap is empty
     */
    public long minKey() {
        if (size == 0) {
            throw new IllegalStateException("minKey of an empty heap");
        }
        return keys[0];
    }

    /** Empties the heap, keeping its arrays. O(1). */
    public void clear() {
        size = 0;
    }

    /** Adds an entry; O(log size), doubling the arrays when full. */
    public void push(long key, int value) {
        if (size == keys.length) {
            keys = Arrays.copyOf(keys, size * 2);
            values = Arrays.copyOf(values, size * 2);
        }
        int i = size++;
        while (i > 0) {
            int p = (i - 1) >>> 1;
            if (keys[p] <= key) {
                break;
            }
            keys[i] = keys[p];
            values[i] = values[p];
            i = p;
        }
        keys[i] = key;
        values[i] = value;
    }

    /**
     * Removes the entry with the smallest key and returns its value. O(log size).
     *
     * @throws IllegalStateException if the heap is empty
     */
    public int pop() {
        if (size == 0) {
            throw new IllegalStateException("pop from an empty heap");
        }
        int top = values[0];
        int n = --size;
        if (n > 0) {
            long key = keys[n];
            int value = values[n];
            int i = 0;
            while (true) {
                int l = 2 * i + 1;
                if (l >= n) {
                    break;
                }
                int r = l + 1;
                int m = (r < n && keys[r] < keys[l]) ? r : l;
                if (keys[m] >= key) {
                    break;
                }
                keys[i] = keys[m];
                values[i] = values[m];
                i = m;
            }
            keys[i] = key;
            values[i] = value;
        }
        return top;
    }
}
