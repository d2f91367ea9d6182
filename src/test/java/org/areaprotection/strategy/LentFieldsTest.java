package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * Multi-stage's planner reading the targets' fields it is lent (made for learning) instead of fields of
 * its own plans as one that searches every distance afresh, through a run's worth of changing
 * situations on one planner; bad loans are refused.
 */
class LentFieldsTest {

    private static GridMap randomMap(SplittableRandom rng, int w, int h) {
        int walls = rng.nextInt(45);
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextInt(100) >= walls;
        }
        return new GridMap("random", w, h, passable);
    }

    @Test
    void aPlannerReadingLentTargetFieldsPlansAsFreshSearches() {
        SplittableRandom rng = new SplittableRandom(1817);
        int plans = 0;
        int manned = 0;
        int placed = 0;
        for (int trial = 0; trial < 40; trial++) {
            GridMap map = randomMap(rng, 10 + rng.nextInt(25), 8 + rng.nextInt(20));
            boolean[] taken = new boolean[map.cells()];
            int[] attackers = CutRoundsTest.pick(rng, map, taken, 1 + rng.nextInt(10));
            int[] targets = CutRoundsTest.pick(rng, map, taken, 1 + rng.nextInt(12));
            int[] defenders = CutRoundsTest.pick(rng, map, taken, rng.nextInt(20));
            if (attackers.length == 0 || targets.length == 0) {
                continue;
            }
            CutPlanner lent = new CutPlanner(map, CutManning.Distances.OWN_FIELDS);
            DistanceField[] fields = new DistanceField[targets.length];
            for (int j = 0; j < targets.length; j++) {
                fields[j] = map.distances().field(targets[j]);
            }
            lent.lendFields(targets, fields);
            CutPlanner.Plan last = null;
            for (int step = 0; step < 30; step++) {
                CutPlanner.Situation s = new CutPlanner.Situation(map, attackers, targets, defenders,
                        last == null ? null : last.goals(), last == null ? 0 : 1, 0, new int[0]);
                CutPlanner.Plan fresh = new CutPlanner(map, CutManning.Distances.SEARCHES, Long.MAX_VALUE).plan(s);
                CutPlanner.Plan own = lent.plan(s);
                assertArrayEquals(fresh.goals(), own.goals(), "trial " + trial + " step " + step);
                assertEquals(fresh.notes(), own.notes(), "trial " + trial + " step " + step);
                plans++;
                manned += fresh.notes().stream().anyMatch(n -> n.contains("-> cut cell")) ? 1 : 0;
                placed += fresh.notes().stream().anyMatch(n -> n.contains("-> open target") || n.contains("second line")) ? 1 : 0;
                last = fresh;
                attackers = wander(rng, map, attackers);
                defenders = wander(rng, map, defenders);
            }
        }
        assertTrue(plans > 600 && manned > 100 && placed > 100, plans + " plans, " + manned + " manned, " + placed + " placed");
    }

    @Test
    void badLoansAreRefused() {
        GridMap map = GridMap.fromRows("room", "....", "....");
        GridMap other = GridMap.fromRows("wide", ".....", ".....");
        DistanceField f = map.distances().field(0);
        CutPlanner own = new CutPlanner(map, CutManning.Distances.OWN_FIELDS);
        assertThrows(IllegalArgumentException.class, () -> own.lendFields(new int[] {0, 1}, new DistanceField[] {f}));
        assertThrows(IllegalArgumentException.class, () -> own.lendFields(new int[] {8}, new DistanceField[] {f}));
        assertThrows(IllegalArgumentException.class,
                () -> own.lendFields(new int[] {0}, new DistanceField[] {other.distances().field(0)}));
        CutPlanner searching = new CutPlanner(map, CutManning.Distances.SEARCHES);
        assertThrows(IllegalArgumentException.class, () -> searching.lendFields(new int[] {0}, new DistanceField[] {f}));
    }

    /** Each agent steps to a random neighbour not taken by another, or stays. */
    private static int[] wander(SplittableRandom rng, GridMap map, int[] agents) {
        int[] out = agents.clone();
        boolean[] taken = new boolean[map.cells()];
        for (int c : out) {
            taken[c] = true;
        }
        int[] nb = new int[4];
        for (int i = 0; i < out.length; i++) {
            int k = map.neighbours(out[i], nb);
            if (k > 0) {
                int v = nb[rng.nextInt(k)];
                if (!taken[v]) {
                    taken[out[i]] = false;
                    taken[v] = true;
                    out[i] = v;
                }
            }
        }
        return out;
    }
}
