package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * TargetFields' distances (BFS cut short at the farthest attacker, kept while the walls stay) equal a
 * plain BFS around the walls at every free attacker, on random maps with moving walls and attackers.
 */
class TargetFieldsTest {
    @Test
    void distancesAtTheAttackersAreExact() {
        long kept = 0;
        long searched = 0;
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
            TargetFields fields = new TargetFields(grid, targets, seed % 4 == 0 ? 0 : Long.MAX_VALUE);
            int[] fromPad = new int[attackers.length];
            int[] fromComponent = new int[attackers.length];
            for (int round = 0; round < 60; round++) {
                if (round % 3 == 0) { // walls change every third round only, so kept fields are used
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
                fields.beginWalls();
                for (int c = 0; c < map.cells(); c++) {
                    if (wall[c]) {
                        grid.wall(c);
                        fields.wall(c);
                    }
                }
                fields.walled();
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
                    int[] got = fields.distances(t, target[t], in, fromPad, fromComponent, k, count);
                    int[] want = bfs(map, wall, target[t]);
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
            kept += fields.kept();
            searched += fields.searched();
        }
        // both ways must happen, or this test checks only one of them
        assertTrue(kept > 200 && searched > 200, kept + " kept, " + searched + " searched");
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
