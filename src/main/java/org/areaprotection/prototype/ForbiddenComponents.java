package org.areaprotection.prototype;

import java.util.Arrays;

/**
 * The components of the passable cells outside a forbidden set, with the values a prototype BFS over
 * each draws (one shuffle of its passable-neighbour list per dequeued cell, forbidden neighbours
 * included in the list). Lets SIM's path estimates skip by count the part of a BFS whose order no
 * longer matters. O(cells) per {@link #update}.
 */
final class ForbiddenComponents {
    private final StaticGrid grid;
    private final int[] label;
    private long[] draws = new long[16];
    private final int[] queue;
    private final int[] nb = new int[4];
    private int[] forbidden;

    ForbiddenComponents(StaticGrid grid) {
        this.grid = grid;
        this.label = new int[grid.cells];
        this.queue = new int[grid.cells];
    }

    /** Labels the components for this forbidden set (counts per cell; positive forbids). */
    void update(int[] forbiddenCounts) {
        this.forbidden = forbiddenCounts;
        Arrays.fill(label, -1);
        int labels = 0;
        for (int s = 0; s < grid.cells; s++) {
            if (!open(s) || label[s] >= 0) {
                continue;
            }
            if (labels == draws.length) {
                draws = Arrays.copyOf(draws, labels * 2);
            }
            long total = 0;
            int head = 0;
            int tail = 0;
            queue[tail++] = s;
            label[s] = labels;
            while (head < tail) {
                int c = queue[head++];
                int k = grid.neighbours(c, nb);
                total += JavaRandom.shuffleDraws(k);
                for (int i = 0; i < k; i++) {
                    if (open(nb[i]) && label[nb[i]] < 0) {
                        label[nb[i]] = labels;
                        queue[tail++] = nb[i];
                    }
                }
            }
            draws[labels++] = total;
        }
    }

    private boolean open(int c) {
        return grid.passable[c] && forbidden[c] == 0;
    }

    /** Values a prototype BFS from {@code source} avoiding the forbidden cells draws in all. */
    long bfsDraws(int source) {
        if (open(source)) {
            return draws[label[source]];
        }
        int k = grid.neighbours(source, nb);
        long total = JavaRandom.shuffleDraws(k);
        for (int i = 0; i < k; i++) {
            int l = open(nb[i]) ? label[nb[i]] : -1;
            boolean seen = l < 0;
            for (int j = 0; j < i && !seen; j++) {
                seen = open(nb[j]) && label[nb[j]] == l;
            }
            if (!seen) {
                total += draws[l];
            }
        }
        return total;
    }

    /** True when {@code target} can be reached from {@code source} avoiding the forbidden cells. */
    boolean reaches(int source, int target) {
        if (!open(target)) {
            return false;
        }
        if (open(source)) {
            return label[source] == label[target];
        }
        int k = grid.neighbours(source, nb);
        for (int i = 0; i < k; i++) {
            if (open(nb[i]) && label[nb[i]] == label[target]) {
                return true;
            }
        }
        return false;
    }
}
