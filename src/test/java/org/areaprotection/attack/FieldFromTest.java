package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * AttackGrid.fieldFrom's distances (a BFS cut short at the farthest sought attacker of the target's
 * component) equal a plain BFS around the walls at every attacker, on random maps with moving walls and
 * attackers; without walls and sought cells it is the map's distance field.
 */
class FieldFromTest {
    @Test
    void distancesAtTheAttackersAreExact() {
        long cutShort = 0;
        for (long seed = 1; seed <= 12; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            int w = 20 + rng.nextInt(15);
            int h = 15 + rng.nextInt(15);
            double density = 0.05 + 0.25 * rng.nextDouble();
            GridMap map = Maps.random(rng, w, h, density);
            AttackGrid grid = new AttackGrid(map);
            int targets = 8;
            int[] target = new int[targets];
            for (int i = 0; i < targets; i++) {
                target[i] = Maps.randomFree(map, rng);
            }
            boolean[] wall = new boolean[map.cells()];
            int[] attackers = new int[10];
            for (int i = 0; i < attackers.length; i++) {
                attackers[i] = Maps.randomFree(map, rng);
            }
            int[] got = new int[grid.paddedCells()];
            int[] fromPad = new int[attackers.length];
            int[] fromComponent = new int[attackers.length];
            for (int round = 0; round < 60; round++) {
                if (round % 3 == 0) {
                    for (int i = 0; i < 6; i++) {
                        int c = rng.nextInt(5) == 0 ? target[rng.nextInt(targets)] : Maps.randomFree(map, rng);
                        wall[c] = !wall[c];
                    }
                }
                for (int i = 0; i < attackers.length; i++) {
                    if (rng.nextInt(3) == 0) {
                        attackers[i] = Maps.randomFree(map, rng);
                    }
                }
                grid.clearWalls();
                for (int c = 0; c < map.cells(); c++) {
                    if (wall[c]) {
                        grid.wall(c);
                    }
                }
                grid.prepareWalls();
                grid.labelComponents();
                int k = 0;
                for (int a : attackers) {
                    if (!wall[a]) {
                        grid.seek(a);
                        fromPad[k] = grid.pad(a);
                        fromComponent[k++] = grid.component(a);
                    }
                }
                for (int t = 0; t < targets; t++) {
                    int in = grid.component(target[t]);
                    int count = 0;
                    for (int i = 0; i < k; i++) {
                        count += in >= 0 && fromComponent[i] == in ? 1 : 0;
                    }
                    if (count == 0) {
                        continue;
                    }
                    grid.fieldFrom(target[t], got, count);
                    int[] want = bfs(map, wall, target[t]);
                    for (int c = 0; c < map.cells(); c++) {
                        cutShort += want[c] != Integer.MAX_VALUE && !AttackGrid.known(got[grid.pad(c)]) ? 1 : 0;
                    }
                    int i = 0;
                    for (int a : attackers) {
                        if (!wall[a]) {
                            if (fromComponent[i] == in) {
                                assertEquals(want[a], got[fromPad[i]], "seed " + seed + " round " + round + " target " + t + " attacker at " + a);
                            } else {
                                assertEquals(Integer.MAX_VALUE, want[a], "a different component, yet reachable");
                            }
                            i++;
                        }
                    }
                }
            }
        }
        // the searches must stop short of their component's far end, or the count is not tested
        assertTrue(cutShort > 10_000, cutShort + " reachable cells left unsearched");
    }

    @Test
    void aFullFieldWithoutWallsIsTheMapsDistances() {
        SplittableRandom rng = new SplittableRandom(3);
        GridMap map = Maps.random(rng, 40, 30, 0.2);
        AttackGrid grid = new AttackGrid(map);
        grid.clearWalls();
        grid.prepareWalls();
        int[] field = new int[grid.paddedCells()];
        for (int k = 0; k < 20; k++) {
            int source = Maps.randomFree(map, rng);
            grid.fieldFrom(source, field, Integer.MAX_VALUE);
            for (int c = 0; c < map.cells(); c++) {
                int want = map.isPassable(c) ? map.distances().between(c, source) : AttackGrid.WALL;
                assertEquals(want, field[grid.pad(c)], "cell " + c + " from " + source);
            }
        }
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
