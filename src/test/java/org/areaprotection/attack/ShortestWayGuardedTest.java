package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * AttackGrid.shortestWayGuarded against the definition: a shortest way from the cell to the goal passes
 * a guarded cell exactly when the shortest way that must pass one (a BFS over (cell, passed a guarded
 * cell) pairs from the goal) is no longer than the cell's distance.
 */
class ShortestWayGuardedTest {
    @Test
    void agreesWithTheTwoLayerSearch() {
        int guardedCells = 0;
        int free = 0;
        for (long seed = 1; seed <= 15; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            int w = 15 + rng.nextInt(20);
            int h = 15 + rng.nextInt(20);
            GridMap map = Maps.random(rng, w, h, 0.2);
            AttackGrid grid = new AttackGrid(map);
            int[] defenders = new int[1 + rng.nextInt(6)];
            for (int d = 0; d < defenders.length; d++) {
                defenders[d] = Maps.randomFree(map, rng);
            }
            grid.guardAround(new AttackerView(map, 0, new int[0], defenders, new int[0], new int[0], new int[0], new int[0], new int[] {1}));
            for (int round = 0; round < 5; round++) {
                int goal = Maps.randomFree(map, rng);
                DistanceField field = map.distances().field(goal);
                int[] via = viaGuard(map, grid, goal);
                grid.forgetShortestWays();
                // asked in a random order, so the remembered answers are used from every side
                for (int i = 0; i < map.cells(); i++) {
                    int c = rng.nextInt(map.cells());
                    if (!map.isPassable(c)) {
                        continue;
                    }
                    boolean want = field.at(c) != Integer.MAX_VALUE && via[c] == field.at(c);
                    assertEquals(want, grid.shortestWayGuarded(c, field), "seed " + seed + " goal " + goal + " cell " + c);
                    guardedCells += want ? 1 : 0;
                    free += want ? 0 : 1;
                }
            }
        }
        assertTrue(guardedCells > 1000 && free > 1000, guardedCells + " guarded, " + free + " free");
    }

    /** Per cell the length of the shortest way to goal that passes a guarded cell (the oracle). */
    private static int[] viaGuard(GridMap map, AttackGrid grid, int goal) {
        int n = map.cells();
        int[] passed = new int[n];
        int[] clean = new int[n];
        Arrays.fill(passed, Integer.MAX_VALUE);
        Arrays.fill(clean, Integer.MAX_VALUE);
        int[] queue = new int[2 * n];
        int head = 0;
        int tail = 0;
        if (grid.isGuarded(goal)) {
            passed[goal] = 0;
            queue[tail++] = goal << 1 | 1;
        } else {
            clean[goal] = 0;
            queue[tail++] = goal << 1;
        }
        int[] nb = new int[4];
        while (head < tail) {
            int state = queue[head++];
            int c = state >>> 1;
            boolean past = (state & 1) == 1;
            int d = past ? passed[c] : clean[c];
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int m = nb[i];
                if (past || grid.isGuarded(m)) {
                    if (passed[m] == Integer.MAX_VALUE) {
                        passed[m] = d + 1;
                        queue[tail++] = m << 1 | 1;
                    }
                } else if (clean[m] == Integer.MAX_VALUE) {
                    clean[m] = d + 1;
                    queue[tail++] = m << 1;
                }
            }
        }
        return passed;
    }

}
