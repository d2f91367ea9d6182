package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * The bidirectional BFS keeps its marks in a bit set per side (cleared after each search) instead of one
 * stamped int per cell and side. This test holds it to the search as it was written with the stamps (the
 * reference below, a copy of that search): the same path, cell for cell, on random maps with random F,
 * forbidden starts, cut pairs and F changing between queries, so that stale marks would show.
 */
class PathEstimatorEquivalenceTest {
    @Test
    void samePathsAsTheStampedSearch() {
        SplittableRandom rng = new SplittableRandom(7);
        int paths = 0;
        int cut = 0;
        int forbiddenStarts = 0;
        for (int trial = 0; trial < 60; trial++) {
            int w = 5 + rng.nextInt(70); // across and within 64-bit words of marks
            int h = 3 + rng.nextInt(30);
            boolean[] passable = new boolean[w * h];
            int wallPercent = rng.nextInt(40);
            for (int c = 0; c < passable.length; c++) {
                passable[c] = rng.nextInt(100) >= wallPercent;
            }
            GridMap map = new GridMap("random", w, h, passable);
            PathEstimator est = new PathEstimator(map, false);
            Reference ref = new Reference(map);
            for (int round = 0; round < 6; round++) {
                int[] f = new int[w * h];
                int k = 0;
                for (int c = 0; c < passable.length; c++) {
                    if (passable[c] && rng.nextInt(100) < 4 * round) {
                        f[k++] = c;
                    }
                }
                int[] cells = Arrays.copyOf(f, k);
                boolean on = round % 3 != 2; // sometimes take F back out again, as a rejected bottleneck does
                est.setForbidden(cells, on);
                ref.setForbidden(cells, on);
                for (int q = 0; q < 40; q++) {
                    int s = rng.nextInt(w * h);
                    int g = rng.nextInt(w * h);
                    int[] expected = ref.path(s, g);
                    int[] actual = est.path(s, g);
                    assertArrayEquals(expected, actual, "path from " + map.format(s) + " to " + map.format(g));
                    if (expected == null) {
                        cut++;
                    } else {
                        paths++;
                        if (est.isForbidden(s)) {
                            forbiddenStarts++;
                        }
                    }
                    if (q % 7 == 0) {
                        est.distance(s, g); // A* between BFS searches: shares the labels, not the marks
                    }
                }
            }
        }
        assertTrue(paths > 3000 && cut > 500 && forbiddenStarts > 20, paths + " paths, " + cut + " cut, "
                + forbiddenStarts + " from a forbidden start");
    }

    /** The stamped bidirectional BFS as it was (PathEstimator before the bit sets), paths only. */
    private static final class Reference {
        private static final int[] DX = {0, -1, 1, 0};
        private final GridMap map;
        private final boolean[] forbidden;
        private final long[] closed;
        private final int[] queueF;
        private final int[] queueB;
        private final int[] columnF;
        private final int[] columnB;
        private final int[] state;
        private final int[] back;
        private int meetU;
        private int meetV;
        private int searchId;

        Reference(GridMap map) {
            this.map = map;
            int cells = map.cells();
            forbidden = new boolean[cells];
            queueF = new int[cells];
            queueB = new int[cells];
            columnF = new int[cells];
            columnB = new int[cells];
            state = new int[2 * cells];
            closed = new long[(cells + 63) >>> 6];
            for (int c = 0; c < cells; c++) {
                if (!map.isPassable(c)) {
                    closed[c >>> 6] |= 1L << c;
                }
            }
            int w = map.width();
            back = new int[] {w, 1, -1, -w};
        }

        void setForbidden(int[] cells, boolean on) {
            for (int c : cells) {
                forbidden[c] = on;
                if (on || !map.isPassable(c)) {
                    closed[c >>> 6] |= 1L << c;
                } else {
                    closed[c >>> 6] &= ~(1L << c);
                }
            }
        }

        int[] path(int start, int goal) {
            if (start == goal) {
                return new int[] {start};
            }
            if (forbidden[goal] || !map.isPassable(goal) || !map.isPassable(start) || !search(start, goal)) {
                return null;
            }
            int len = 1;
            for (int c = meetU; c != start; c = parent(c, 0)) {
                len++;
            }
            for (int c = meetV; c != goal; c = parent(c, 1)) {
                len++;
            }
            int[] out = new int[len + 1];
            int i = 0;
            for (int c = meetU; c != start; c = parent(c, 0)) {
                i++;
            }
            int j = i;
            for (int c = meetU; ; c = parent(c, 0)) {
                out[j--] = c;
                if (c == start) {
                    break;
                }
            }
            j = i + 1;
            for (int c = meetV; ; c = parent(c, 1)) {
                out[j++] = c;
                if (c == goal) {
                    break;
                }
            }
            return out;
        }

        private int parent(int c, int side) {
            return c + back[state[2 * c + side] & 3];
        }

        private boolean search(int start, int goal) {
            int id = ++searchId << 2;
            int fHead = 0;
            int fTail = 0;
            int bHead = 0;
            int bTail = 0;
            int w = map.width();
            int cells = map.cells();
            state[2 * start] = id;
            columnF[fTail] = start % w;
            queueF[fTail++] = start;
            state[2 * goal + 1] = id;
            columnB[bTail] = goal % w;
            queueB[bTail++] = goal;
            while (fHead < fTail && bHead < bTail) {
                boolean forward = fTail - fHead <= bTail - bHead;
                int own = forward ? 0 : 1;
                int[] q = forward ? queueF : queueB;
                int[] col = forward ? columnF : columnB;
                int head = forward ? fHead : bHead;
                int tail = forward ? fTail : bTail;
                int end = tail;
                for (; head < end; head++) {
                    int c = q[head];
                    int x = col[head];
                    for (int dir = 0; dir < 4; dir++) {
                        int v = step(c, x, dir, w, cells);
                        if (v < 0) {
                            continue;
                        }
                        int vx = x + DX[dir];
                        if ((closed[v >>> 6] & (1L << v)) != 0) {
                            continue;
                        }
                        if ((state[2 * v + 1 - own] & ~3) == id) {
                            meetU = forward ? c : v;
                            meetV = forward ? v : c;
                            return true;
                        }
                        if ((state[2 * v + own] & ~3) != id) {
                            state[2 * v + own] = id | dir;
                            col[tail] = vx;
                            q[tail++] = v;
                        }
                    }
                }
                if (forward) {
                    fHead = head;
                    fTail = tail;
                } else {
                    bHead = head;
                    bTail = tail;
                }
            }
            return false;
        }

        private static int step(int c, int x, int dir, int w, int cells) {
            switch (dir) {
                case 0:
                    return c < w ? -1 : c - w;
                case 1:
                    return x == 0 ? -1 : c - 1;
                case 2:
                    return x == w - 1 ? -1 : c + 1;
                default:
                    return c + w >= cells ? -1 : c + w;
            }
        }
    }
}
