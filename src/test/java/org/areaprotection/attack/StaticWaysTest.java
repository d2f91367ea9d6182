package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * StaticWays remembers each attacker's way and walks only the new part, yet every answer is the way the
 * field gives when walked in full from the cell asked (lowest-numbered nearer neighbour at each step):
 * for attackers that step along shortest ways, step aside, stand still, jump and change targets.
 */
class StaticWaysTest {
    @Test
    void remembersWaysExactly() {
        int compared = 0;
        int[] nb = new int[4];
        for (long seed = 1; seed <= 20; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            GridMap map = Maps.random(rng, 10 + rng.nextInt(30), 10 + rng.nextInt(30), 0.2);
            int attackers = 1 + rng.nextInt(4);
            StaticWays ways = new StaticWays(map, attackers);
            int[] cell = new int[attackers];
            int[] target = new int[attackers];
            for (int a = 0; a < attackers; a++) {
                cell[a] = Maps.randomFree(map, rng);
                target[a] = Maps.randomFree(map, rng);
            }
            for (int look = 0; look < 60; look++) {
                for (int a = 0; a < attackers; a++) {
                    int move = rng.nextInt(10);
                    if (move == 0) {
                        cell[a] = Maps.randomFree(map, rng); // a jump
                    } else if (move == 1) {
                        target[a] = Maps.randomFree(map, rng); // another target
                    }
                    DistanceField field = map.distances().field(target[a]);
                    if (move >= 2 && move < 6) {
                        cell[a] = stepNearer(map, field, cell[a], rng, nb); // along a shortest way, any tie-break
                    } else if (move >= 6 && move < 8) {
                        cell[a] = step(map, cell[a], rng, nb); // a step to any neighbour, or none
                    }
                    int[] want = walk(map, field, cell[a], target[a], nb);
                    int length = ways.wayFrom(a, cell[a], target[a], field);
                    String where = "seed " + seed + " look " + look + " attacker " + a;
                    if (want == null) {
                        assertEquals(Integer.MAX_VALUE, length, where);
                        continue;
                    }
                    assertEquals(want.length, length, where);
                    for (int d = 0; d < length; d++) {
                        assertEquals(want[d], ways.cell(a, d), where + " distance " + d);
                    }
                    compared++;
                }
            }
        }
        assertTrue(compared > 1500, compared + " ways compared");
    }

    /** The way in full: cells by distance to the goal (index 0 the goal), null when out of reach. */
    private static int[] walk(GridMap map, DistanceField field, int from, int goal, int[] nb) {
        if (field.at(from) == Integer.MAX_VALUE) {
            return null;
        }
        int[] out = new int[field.at(from)];
        for (int c = from; c != goal;) {
            int k = map.neighbours(c, nb);
            int next = -1;
            for (int i = 0; i < k; i++) {
                if (field.at(nb[i]) == field.at(c) - 1 && (next < 0 || nb[i] < next)) {
                    next = nb[i];
                }
            }
            c = next;
            out[field.at(c)] = c;
        }
        return out;
    }

    /** A random neighbour of c one step nearer the goal of field, or c where none. */
    private static int stepNearer(GridMap map, DistanceField field, int c, SplittableRandom rng, int[] nb) {
        int k = map.neighbours(c, nb);
        int found = 0;
        for (int i = 0; i < k; i++) {
            if (field.at(c) != Integer.MAX_VALUE && field.at(nb[i]) == field.at(c) - 1) {
                nb[found++] = nb[i];
            }
        }
        return found == 0 ? c : nb[rng.nextInt(found)];
    }

    /** A random passable neighbour of c, or c itself. */
    private static int step(GridMap map, int c, SplittableRandom rng, int[] nb) {
        int k = map.neighbours(c, nb);
        int i = rng.nextInt(k + 1);
        return i == k ? c : nb[i];
    }
}
