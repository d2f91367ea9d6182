package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * WaveDistances (many sources' BFS at once, 64 per word) gives at every sought cell exactly a plain BFS's
 * distance around the walls from every source, and UNREACHABLE exactly where the plain BFS does not
 * reach: on random maps with obstacles, moving walls (some on targets), sealed-off pockets, more than 64
 * and more than 128 sources, sought cells on sources and sources on sought cells.
 */
class WaveDistancesTest {
    @Test
    void distancesEqualAPlainBfsFromEachSource() {
        long pairs = 0;
        long unreachable = 0;
        long zero = 0;
        for (long seed = 1; seed <= 40; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            int w = 8 + rng.nextInt(30);
            int h = 5 + rng.nextInt(25);
            // up to 40% obstacles: many maps fall apart into components
            GridMap map = Maps.random(rng, w, h, 0.05 + 0.35 * rng.nextDouble());
            if (free(map) < 4) {
                continue;
            }
            AttackGrid grid = new AttackGrid(map);
            WaveDistances waves = new WaveDistances(grid);
            int[] counts = {1, 7, 64, 65, 130};
            int targets = Math.min(counts[rng.nextInt(counts.length)], free(map));
            int[] target = distinctFree(map, rng, targets);
            int[] attacker = new int[1 + rng.nextInt(40)];
            boolean[] wall = new boolean[map.cells()];
            int[] sources = new int[targets];
            int[] sought = new int[attacker.length];
            int[] out = new int[targets * attacker.length];
            for (int round = 0; round < 12; round++) {
                for (int i = 0; i < 1 + rng.nextInt(map.cells() / 6 + 1); i++) {
                    int c = rng.nextInt(4) == 0 ? target[rng.nextInt(targets)] : Maps.randomFree(map, rng);
                    wall[c] = !wall[c];
                }
                for (int i = 0; i < attacker.length; i++) {
                    // some attackers stand on targets (distance 0 to that one)
                    attacker[i] = rng.nextInt(5) == 0 ? target[rng.nextInt(targets)] : Maps.randomFree(map, rng);
                }
                grid.clearWalls();
                for (int c = 0; c < map.cells(); c++) {
                    if (wall[c]) {
                        grid.wall(c);
                    }
                }
                grid.prepareWalls();
                grid.labelComponents();
                int s = 0;
                for (int t : target) {
                    if (!wall[t]) {
                        sources[s++] = t;
                    }
                }
                int k = 0;
                for (int a : attacker) {
                    if (!wall[a]) {
                        sought[k++] = a;
                    }
                }
                waves.distances(sources, s, sought, k, out);
                for (int j = 0; j < s; j++) {
                    int[] want = bfs(map, wall, sources[j]);
                    for (int i = 0; i < k; i++) {
                        assertEquals(want[sought[i]], out[i * s + j], "seed " + seed + " round " + round + " source " + sources[j]
                                + " sought " + sought[i]);
                        pairs++;
                        unreachable += want[sought[i]] == Integer.MAX_VALUE ? 1 : 0;
                        zero += want[sought[i]] == 0 ? 1 : 0;
                    }
                }
            }
        }
        // the cases the comparison is meant to cover did occur
        assertTrue(pairs > 100_000, pairs + " pairs");
        assertTrue(unreachable > 1_000, unreachable + " unreachable pairs");
        assertTrue(zero > 100, zero + " sought cells on their source");
    }

    @Test
    void noSourcesOrNoSoughtCellsIsNoWork() {
        GridMap map = Maps.random(new SplittableRandom(5), 10, 10, 0.0);
        AttackGrid grid = new AttackGrid(map);
        grid.clearWalls();
        grid.prepareWalls();
        grid.labelComponents();
        WaveDistances waves = new WaveDistances(grid);
        int[] out = {42};
        waves.distances(new int[0], 0, new int[] {3}, 1, out);
        waves.distances(new int[] {3}, 1, new int[0], 0, out);
        assertEquals(42, out[0]);
    }

    @Test
    void aWallAsSourceOrSoughtIsRejected() {
        GridMap map = Maps.random(new SplittableRandom(5), 10, 10, 0.0);
        AttackGrid grid = new AttackGrid(map);
        grid.clearWalls();
        grid.wall(7);
        grid.prepareWalls();
        grid.labelComponents();
        WaveDistances waves = new WaveDistances(grid);
        int[] out = new int[4];
        assertThrows(IllegalArgumentException.class, () -> waves.distances(new int[] {7}, 1, new int[] {3}, 1, out));
        assertThrows(IllegalArgumentException.class, () -> waves.distances(new int[] {3}, 1, new int[] {7}, 1, out));
        assertThrows(IllegalArgumentException.class, () -> waves.distances(new int[] {3, 4}, 2, new int[] {5, 6}, 2, new int[3]));
    }

    private static int free(GridMap map) {
        int n = 0;
        for (int c = 0; c < map.cells(); c++) {
            n += map.isPassable(c) ? 1 : 0;
        }
        return n;
    }

    private static int[] distinctFree(GridMap map, SplittableRandom rng, int count) {
        int[] out = new int[count];
        boolean[] used = new boolean[map.cells()];
        for (int i = 0; i < count; i++) {
            int c;
            do {
                c = Maps.randomFree(map, rng);
            } while (used[c]);
            used[c] = true;
            out[i] = c;
        }
        return out;
    }

    /** A plain BFS from source around the static obstacles and the walls (the oracle). */
    private static int[] bfs(GridMap map, boolean[] wall, int source) {
        int[] dist = new int[map.cells()];
        Arrays.fill(dist, Integer.MAX_VALUE);
        if (wall[source]) {
            return dist;
        }
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        dist[source] = 0;
        queue.add(source);
        int[] nb = new int[4];
        while (!queue.isEmpty()) {
            int c = queue.poll();
            int n = map.neighbours(c, nb);
            for (int i = 0; i < n; i++) {
                if (!wall[nb[i]] && dist[nb[i]] == Integer.MAX_VALUE) {
                    dist[nb[i]] = dist[c] + 1;
                    queue.add(nb[i]);
                }
            }
        }
        return dist;
    }
}
