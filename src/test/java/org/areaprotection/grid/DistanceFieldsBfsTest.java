package org.areaprotection.grid;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The padded BFS kernel against a plain, bounds-checked BFS written here from the definition. */
class DistanceFieldsBfsTest {
    private static final int U = DistanceFields.UNREACHABLE;

    /** Breadth-first search with explicit coordinates and bounds checks: the reference. */
    private static int[] reference(GridMap map, int[] sources) {
        int w = map.width();
        int h = map.height();
        int[] dist = new int[map.cells()];
        Arrays.fill(dist, U);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int s : sources) {
            if (map.isPassable(s) && dist[s] == U) {
                dist[s] = 0;
                queue.add(s);
            }
        }
        int[][] steps = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};
        while (!queue.isEmpty()) {
            int c = queue.poll();
            for (int[] d : steps) {
                int x = c % w + d[0];
                int y = c / w + d[1];
                if (x >= 0 && y >= 0 && x < w && y < h && map.isPassable(y * w + x) && dist[y * w + x] == U) {
                    dist[y * w + x] = dist[c] + 1;
                    queue.add(y * w + x);
                }
            }
        }
        return dist;
    }

    private static GridMap random(SplittableRandom rng, int w, int h, double open) {
        boolean[] p = new boolean[w * h];
        for (int c = 0; c < p.length; c++) {
            p[c] = rng.nextDouble() < open;
        }
        return new GridMap("r" + w + "x" + h, w, h, p);
    }

    private static void check(GridMap map, int[] sources) {
        int[] dist = new int[map.cells()];
        Arrays.fill(dist, 12345); // stale contents must all be overwritten
        int[] queue = new int[map.cells()];
        int[] out = DistanceFields.bfs(map, sources, dist, queue);
        assertSame(dist, out);
        assertArrayEquals(reference(map, sources), dist, map.name() + " from " + Arrays.toString(sources));
    }

    @Test
    void randomMapsOfEveryShapeMatchThePlainBfs() {
        SplittableRandom rng = new SplittableRandom(18);
        for (int round = 0; round < 400; round++) {
            // shapes include one row, one column and single cells; open cells reach the border
            int w = 1 + rng.nextInt(round % 4 == 0 ? 3 : 60);
            int h = 1 + rng.nextInt(round % 4 == 1 ? 3 : 60);
            GridMap map = random(rng, w, h, 0.3 + 0.7 * rng.nextDouble());
            check(map, new int[] {rng.nextInt(map.cells())});
            int k = rng.nextInt(6);
            int[] sources = new int[k];
            for (int i = 0; i < k; i++) {
                sources[i] = rng.nextInt(map.cells());
            }
            check(map, sources); // possibly empty, possibly blocked sources
            if (k > 0) {
                int[] twice = Arrays.copyOf(sources, 2 * k);
                System.arraycopy(sources, 0, twice, k, k);
                check(map, twice); // duplicates count once
            }
        }
    }

    @Test
    void aLargeMapThenSmallOnesReuseTheScratchWithoutTrace() {
        SplittableRandom rng = new SplittableRandom(5);
        GridMap large = random(rng, 120, 90, 0.8);
        check(large, new int[] {large.cell(60, 45)});
        for (int round = 0; round < 20; round++) {
            GridMap small = random(rng, 1 + rng.nextInt(9), 1 + rng.nextInt(9), 0.7);
            check(small, new int[] {rng.nextInt(small.cells()), rng.nextInt(small.cells())});
        }
        check(large, new int[] {0, large.cells() - 1});
    }

    @Test
    void fullyOpenAndSingleCellMapsGiveManhattanDistances() {
        GridMap open = GridMap.fromRows("open", "....", "....", "....");
        int[] dist = DistanceFields.bfs(open, open.cell(3, 0), new int[open.cells()], new int[open.cells()]);
        for (int c = 0; c < open.cells(); c++) {
            assertEquals(open.manhattan(c, open.cell(3, 0)), dist[c], "cell " + c);
        }
        GridMap one = GridMap.fromRows("one", ".");
        assertArrayEquals(new int[] {0}, DistanceFields.bfs(one, 0, new int[1], new int[1]));
        GridMap wall = GridMap.fromRows("wall", "@");
        assertArrayEquals(new int[] {U}, DistanceFields.bfs(wall, 0, new int[1], new int[1]));
        GridMap row = GridMap.fromRows("row", "..@..");
        assertArrayEquals(new int[] {1, 0, U, U, U}, DistanceFields.bfs(row, 1, new int[5], new int[5]));
    }

    @Test
    void aLongerDistArrayIsFilledPastTheCells() {
        GridMap row = GridMap.fromRows("row", "...");
        int[] dist = new int[5];
        Arrays.fill(dist, 7);
        assertArrayEquals(new int[] {0, 1, 2, U, U}, DistanceFields.bfs(row, 0, dist, new int[3]));
    }
}
