package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * {@link Goals.Nearest}, which stops at the layer where it has found enough cells, gives the first
 * {@code count} free cells of the order a whole distance field gives (distance to the nearest target,
 * then index), and marks exactly those used; on random maps with walls, blocked and repeated targets,
 * pockets no target reaches and more cells asked for than there are.
 */
class NearestFreeCellsTest {

    @Test
    void theFirstFreeCellsByDistanceThenIndexAsAWholeFieldOrdersThem() {
        SplittableRandom rng = new SplittableRandom(61);
        int partial = 0;
        for (int trial = 0; trial < 300; trial++) {
            int w = 3 + rng.nextInt(20);
            int h = 2 + rng.nextInt(15);
            boolean[] open = new boolean[w * h];
            int walls = rng.nextInt(45);
            for (int c = 0; c < open.length; c++) {
                open[c] = rng.nextInt(100) >= walls;
            }
            GridMap map = new GridMap("random", w, h, open);
            int[] targets = new int[1 + rng.nextInt(6)];
            for (int i = 0; i < targets.length; i++) {
                targets[i] = rng.nextInt(map.cells()); // may be blocked or repeated
            }
            boolean[] used = new boolean[map.cells()];
            for (int c = 0; c < used.length; c++) {
                used[c] = rng.nextInt(4) == 0;
            }
            int count = rng.nextInt(map.cells() + 3);
            int[] dist = DistanceFields.bfs(map, targets, new int[map.cells()], new int[map.cells()]);
            long[] keyed = new long[map.cells()];
            int n = 0;
            for (int c = 0; c < map.cells(); c++) {
                if (dist[c] != DistanceFields.UNREACHABLE && !used[c]) {
                    keyed[n++] = ((long) dist[c] << 32) | c;
                }
            }
            Arrays.sort(keyed, 0, n);
            int[] want = new int[Math.min(count, n)];
            boolean[] wantUsed = used.clone();
            for (int i = 0; i < want.length; i++) {
                want[i] = (int) keyed[i];
                wantUsed[want[i]] = true;
            }
            Goals.Nearest nearest = new Goals.Nearest(map);
            nearest.freeCells(targets, used.clone(), 1); // a search before must leave nothing behind
            int[] got = nearest.freeCells(targets, used, count);
            assertArrayEquals(want, got, "trial " + trial);
            assertArrayEquals(wantUsed, used, "trial " + trial);
            partial += want.length < n ? 1 : 0;
        }
        assertTrue(partial > 100, partial + " trials stopped before the last layer");
    }
}
