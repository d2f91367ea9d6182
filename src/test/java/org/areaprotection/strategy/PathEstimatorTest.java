package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** Estimated paths and lengths are shortest avoiding F, checked against a plain BFS on the map minus F. */
class PathEstimatorTest {
    @Test
    void pathsAreShortestAndAvoidTheForbiddenCells() {
        SplittableRandom rng = new SplittableRandom(42);
        int checked = 0;
        int cut = 0;
        for (int trial = 0; trial < 20; trial++) {
            int w = 12 + rng.nextInt(10);
            int h = 8 + rng.nextInt(10);
            boolean[] passable = new boolean[w * h];
            for (int c = 0; c < passable.length; c++) {
                passable[c] = rng.nextInt(100) >= 25;
            }
            GridMap map = new GridMap("random", w, h, passable);
            PathEstimator est = new PathEstimator(map, false);
            for (int round = 0; round < 4; round++) {
                // a new F each round: labels from an earlier failure must not leak into the next round
                boolean[] forbidden = new boolean[w * h];
                int[] all = new int[w * h];
                for (int c = 0; c < all.length; c++) {
                    all[c] = c;
                }
                est.setForbidden(all, false);
                int k = 0;
                int[] f = new int[w * h];
                for (int c = 0; c < passable.length; c++) {
                    if (passable[c] && rng.nextInt(100) < 10 * round) {
                        forbidden[c] = true;
                        f[k++] = c;
                    }
                }
                est.setForbidden(java.util.Arrays.copyOf(f, k), true);
                for (int q = 0; q < 30; q++) {
                    int s = rng.nextInt(w * h);
                    int g = rng.nextInt(w * h);
                    if (!passable[s] || !passable[g] || s == g) {
                        continue;
                    }
                    int expected = reference(map, passable, forbidden, s, g);
                    // the length alone (A*, sharing the search stamps and the labels), then the path
                    assertEquals(expected == DistanceFields.UNREACHABLE ? -1 : expected, est.distance(s, g),
                            "distance from " + map.format(s) + " to " + map.format(g));
                    int[] p = est.path(s, g);
                    checked++;
                    if (expected == DistanceFields.UNREACHABLE) {
                        assertNull(p);
                        cut++;
                        continue;
                    }
                    assertEquals(expected, p.length - 1, "length from " + map.format(s) + " to " + map.format(g));
                    assertEquals(s, p[0]);
                    assertEquals(g, p[p.length - 1]);
                    for (int i = 1; i < p.length; i++) {
                        assertTrue(map.adjacent(p[i - 1], p[i]));
                        assertTrue(passable[p[i]]);
                        assertFalse(forbidden[p[i]], "enters a forbidden cell");
                    }
                }
            }
        }
        assertTrue(checked > 1000 && cut > 100 && checked - cut > 500, checked + " queries, " + cut + " cut");
    }

    @Test
    void samePathEveryTime() {
        GridMap map = GridMap.fromRows("open", "..........", "..........", "..........", "..........");
        PathEstimator a = new PathEstimator(map, false);
        PathEstimator b = new PathEstimator(map, false);
        int s = map.cell(0, 0);
        int g = map.cell(9, 3);
        int[] first = a.path(s, g);
        a.path(g, s);
        assertEquals(java.util.Arrays.toString(first), java.util.Arrays.toString(a.path(s, g)));
        assertEquals(java.util.Arrays.toString(first), java.util.Arrays.toString(b.path(s, g)));
    }

    /** Plain BFS on the map without F (the start exempt), as the yardstick. */
    private static int reference(GridMap map, boolean[] passable, boolean[] forbidden, int s, int g) {
        boolean[] open = passable.clone();
        for (int c = 0; c < open.length; c++) {
            if (forbidden[c] && c != s) {
                open[c] = false;
            }
        }
        GridMap m = new GridMap("ref", map.width(), map.height(), open);
        int[] dist = DistanceFields.bfs(m, s, new int[m.cells()], new int[m.cells()]);
        return dist[g];
    }
}
