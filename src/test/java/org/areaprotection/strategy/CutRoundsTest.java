package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.BoundedBfs;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * The cut planner's manning and placing in rounds of doubling radius (what large maps take) decide
 * exactly as with every distance known, and as with distances read from fields (the map's, min-cut's
 * on small maps, or the planner's own, multi-stage's): same goals, same notes, on random maps
 * with walls, pockets no defender reaches, cut cells with deadlines, kept goals and more cells than
 * defenders or the other way round.
 */
class CutRoundsTest {

    private static GridMap randomMap(SplittableRandom rng) {
        int w = 6 + rng.nextInt(20);
        int h = 5 + rng.nextInt(16);
        int walls = rng.nextInt(40);
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextInt(100) >= walls;
        }
        return new GridMap("random", w, h, passable);
    }

    /** {@code n} distinct passable cells not in {@code taken} (fewer if the map has no more), marked taken. */
    static int[] pick(SplittableRandom rng, GridMap map, boolean[] taken, int n) {
        int[] out = new int[n];
        int k = 0;
        for (int tries = 0; k < n && tries < 50 * map.cells(); tries++) {
            int c = rng.nextInt(map.cells());
            if (map.isPassable(c) && !taken[c]) {
                taken[c] = true;
                out[k++] = c;
            }
        }
        return Arrays.copyOf(out, k);
    }

    @Test
    void roundsOfDoublingRadiusPlanExactlyAsAllDistances() {
        SplittableRandom rng = new SplittableRandom(1918);
        int plans = 0;
        int manned = 0;
        int placed = 0;
        for (int trial = 0; trial < 400; trial++) {
            GridMap map = randomMap(rng);
            boolean[] taken = new boolean[map.cells()];
            int[] attackers = pick(rng, map, taken, 1 + rng.nextInt(12));
            int[] targets = pick(rng, map, taken, 1 + rng.nextInt(15));
            int[] defenders = pick(rng, map, taken, rng.nextInt(30));
            if (attackers.length == 0 || targets.length == 0) {
                continue;
            }
            int[] currentGoals = null;
            if (rng.nextBoolean()) {
                currentGoals = new int[defenders.length];
                boolean[] goalTaken = new boolean[map.cells()];
                for (int d = 0; d < defenders.length; d++) {
                    int[] g = pick(rng, map, goalTaken, 1);
                    currentGoals[d] = rng.nextInt(3) == 0 && targets.length > 0 && !goalTaken[targets[d % targets.length]]
                            ? targets[d % targets.length] : g.length > 0 ? g[0] : defenders[d];
                    goalTaken[currentGoals[d]] = true;
                }
            }
            CutPlanner.Situation s = new CutPlanner.Situation(map, attackers, targets, defenders, currentGoals,
                    rng.nextInt(2), rng.nextInt(3) - 1, new int[0]);
            CutPlanner.Plan all = new CutPlanner(map, CutManning.Distances.SEARCHES, Long.MAX_VALUE).plan(s);
            CutPlanner.Plan rounds = new CutPlanner(map, CutManning.Distances.SEARCHES, 0).plan(s);
            CutPlanner.Plan fields = new CutPlanner(map, CutManning.Distances.MAP_FIELDS, 0).plan(s);
            CutPlanner.Plan own = new CutPlanner(map, CutManning.Distances.OWN_FIELDS, 0).plan(s);
            assertArrayEquals(all.goals(), rounds.goals(), "trial " + trial + "\n" + String.join("\n", all.notes()));
            assertEquals(all.notes(), rounds.notes(), "trial " + trial);
            assertArrayEquals(all.cut(), rounds.cut(), "trial " + trial);
            assertArrayEquals(all.goals(), fields.goals(), "trial " + trial);
            assertEquals(all.notes(), fields.notes(), "trial " + trial);
            assertEquals(all.notes(), own.notes(), "trial " + trial);
            plans++;
            manned += all.notes().stream().anyMatch(n -> n.contains("-> cut cell")) ? 1 : 0;
            placed += all.notes().stream().anyMatch(n -> n.contains("-> open target") || n.contains("second line")) ? 1 : 0;
        }
        // the instances exercise both steps, not only trivial plans
        assertTrue(plans > 300 && manned > 100 && placed > 100, plans + " plans, " + manned + " manned, " + placed + " placed");
    }

    @Test
    void aSearchCutShortByItsRadiusSaysSo() {
        GridMap line = new GridMap("line", 9, 1, new boolean[] {true, true, true, true, true, false, true, true, true});
        BoundedBfs bfs = new BoundedBfs(line);
        bfs.members(new int[] {3, 7}, 2);
        int[] out = new int[2];
        assertEquals(1, bfs.distances(0, 3, 2, out));
        assertTrue(bfs.capped(), "cell 4 is at the radius and might lead on");
        assertEquals(1, bfs.distances(0, 10, 2, out));
        assertEquals(false, bfs.capped(), "the wall ends the component: nothing farther, whatever the radius");
        assertEquals(1, bfs.distances(6, 1, 2, out));
        assertTrue(bfs.capped());
        bfs.members(new int[] {3}, 1);
        assertEquals(1, bfs.distances(0, 3, 1, out));
        assertEquals(false, bfs.capped(), "every member met");
        assertEquals(0, bfs.distances(0, -1, 1, out));
        assertTrue(bfs.capped(), "a negative radius meets nobody it needed");
        assertThrows(IllegalArgumentException.class, () -> new CutManning(line, CutManning.Distances.SEARCHES, -1));
    }
}
