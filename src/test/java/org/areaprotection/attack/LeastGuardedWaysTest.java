package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.PriorityQueue;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * AttackGrid.waysTo (level by level, no heap) gives Dijkstra's costs exactly, on random maps and guards;
 * the lazy search (startWaysTo, wayCost) gives the same costs and next steps for the cells asked, however
 * far the last search ran and after the guards change.
 */
class LeastGuardedWaysTest {
    @Test
    void costsAreDijkstras() {
        for (long seed = 1; seed <= 20; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            int w = 10 + rng.nextInt(30);
            int h = 10 + rng.nextInt(30);
            GridMap map = Maps.random(rng, w, h, 0.25);
            AttackGrid grid = new AttackGrid(map);
            int[] defenders = new int[1 + rng.nextInt(12)];
            for (int d = 0; d < defenders.length; d++) {
                defenders[d] = Maps.randomFree(map, rng);
            }
            grid.guardAround(new AttackerView(map, 0, new int[0], defenders, new int[0], new int[0], new int[0], new int[0], new int[] {1}));
            for (int round = 0; round < 4; round++) {
                int[] targets = new int[1 + rng.nextInt(6)];
                for (int i = 0; i < targets.length; i++) {
                    targets[i] = rng.nextInt(4) == 0 ? defenders[rng.nextInt(defenders.length)] : Maps.randomFree(map, rng);
                }
                long[] want = dijkstra(map, grid, targets);
                assertArrayEquals(want, grid.waysTo(targets, targets.length).clone(), "seed " + seed + " round " + round);
            }
        }
    }

    @Test
    void lazySearchAnswersAsTheWholeOne() {
        int reached = 0;
        for (long seed = 1; seed <= 20; seed++) {
            SplittableRandom rng = new SplittableRandom(100 + seed);
            GridMap map = Maps.random(rng, 10 + rng.nextInt(30), 10 + rng.nextInt(30), 0.25);
            AttackGrid grid = new AttackGrid(map);
            for (int round = 0; round < 4; round++) {
                // new guards each round: the lazy search must answer for these, not the last round's
                int[] defenders = new int[1 + rng.nextInt(12)];
                for (int d = 0; d < defenders.length; d++) {
                    defenders[d] = Maps.randomFree(map, rng);
                }
                grid.guardAround(new AttackerView(map, 0, new int[0], defenders, new int[0], new int[0], new int[0], new int[0], new int[] {1}));
                int[] targets = new int[1 + rng.nextInt(6)];
                for (int i = 0; i < targets.length; i++) {
                    targets[i] = rng.nextInt(4) == 0 ? defenders[rng.nextInt(defenders.length)] : Maps.randomFree(map, rng);
                }
                long[] want = dijkstra(map, grid, targets);
                assertArrayEquals(want, grid.waysTo(targets, targets.length).clone(), "seed " + seed + " round " + round);
                int[] next = new int[map.cells()];
                for (int c = 0; c < map.cells(); c++) {
                    next[c] = map.isPassable(c) && want[c] != Long.MAX_VALUE ? grid.nextOnWay(c) : -2;
                }
                grid.startWaysTo(targets, targets.length);
                // a few cells asked in a random order, each followed along its way as the detour's walk does
                int asked = rng.nextInt(8);
                for (int i = 0; i < asked; i++) {
                    int c = Maps.randomFree(map, rng);
                    assertEquals(want[c], grid.wayCost(c), "seed " + seed + " round " + round + " cell " + c);
                    while (want[c] != Long.MAX_VALUE && want[c] > 0) {
                        int n = grid.nextOnWay(c);
                        assertEquals(next[c], n, "seed " + seed + " round " + round + " next of " + c);
                        assertEquals(want[n], grid.wayCost(n), "seed " + seed + " round " + round + " cell " + n);
                        c = n;
                        reached++;
                    }
                }
                // round ends with the search run part way (or not at all): the next start must not mind
            }
        }
        assertTrue(reached > 500, reached + " steps followed");
    }

    /** The oracle: Dijkstra with a priority queue, entering a cell costing its weight. */
    private static long[] dijkstra(GridMap map, AttackGrid grid, int[] targets) {
        long[] cost = new long[map.cells()];
        Arrays.fill(cost, Long.MAX_VALUE);
        PriorityQueue<long[]> open = new PriorityQueue<>((a, b) -> Long.compare(a[0], b[0]));
        for (int t : targets) {
            cost[t] = 0;
            open.add(new long[] {0, t});
        }
        int[] nb = new int[4];
        while (!open.isEmpty()) {
            long[] e = open.poll();
            int c = (int) e[1];
            if (e[0] != cost[c]) {
                continue;
            }
            long through = e[0] + grid.weight(c);
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                if (through < cost[nb[i]]) {
                    cost[nb[i]] = through;
                    open.add(new long[] {through, nb[i]});
                }
            }
        }
        return cost;
    }

}
