package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.testing.Drawing;
import org.junit.jupiter.api.Test;

/**
 * Greedy and strict greedy search outwards from each defender instead of reading a distance field per
 * target. This test holds them to the rules as they were written with one field per target (the
 * reference below): same goals and same explanation, on random maps with walls, closed-off pockets,
 * unreachable targets, and more or fewer defenders than targets, including radii past the first round.
 */
class OutwardSearchEquivalenceTest {
    /** The rule of SPEC §5 with exact fields: each defender in turn, nearest free target, lower cell on ties. */
    private static int[] referenceGreedy(DefenderView v) {
        return referenceGreedy(v, new int[Math.min(v.defenders(), v.targetCount())]);
    }

    /** As {@link #referenceGreedy(DefenderView)}, with each defender's distance to its target put in {@code dists}. */
    private static int[] referenceGreedy(DefenderView v, int[] dists) {
        int n = v.defenders();
        int m = v.targetCount();
        int[] goals = new int[Math.min(n, m)];
        boolean[] taken = new boolean[m];
        for (int d = 0; d < goals.length; d++) {
            int best = -1;
            int bestDist = 0;
            for (int t = 0; t < m; t++) {
                if (taken[t]) {
                    continue;
                }
                int dist = v.map().distances().to(v.target(t))[v.defenderStart(d)];
                if (best < 0 || Integer.compareUnsigned(dist, bestDist) < 0) {
                    best = t;
                    bestDist = dist;
                }
            }
            taken[best] = true;
            goals[d] = v.target(best);
            dists[d] = bestDist;
        }
        return goals;
    }

    /** Strict greedy with every pair listed and sorted by (distance, defender, target cell). */
    private static int[] referenceStrict(DefenderView v) {
        int n = v.defenders();
        int m = v.targetCount();
        long[] keys = new long[n * m];
        for (int t = 0; t < m; t++) {
            int[] field = v.map().distances().to(v.target(t));
            for (int d = 0; d < n; d++) {
                keys[d * m + t] = ((long) field[v.defenderStart(d)] << 32) | (d * m + t);
            }
        }
        Arrays.sort(keys);
        int[] goals = new int[n];
        Arrays.fill(goals, -1);
        boolean[] taken = new boolean[m];
        int assigned = 0;
        for (int i = 0; i < keys.length && assigned < Math.min(n, m); i++) {
            int d = (int) keys[i] / m;
            int t = (int) keys[i] % m;
            if (goals[d] < 0 && !taken[t]) {
                goals[d] = v.target(t);
                taken[t] = true;
                assigned++;
            }
        }
        return goals;
    }

    private static DefenderView randomView(SplittableRandom rng) {
        int w = 3 + rng.nextInt(60);
        int h = 3 + rng.nextInt(60);
        double walls = rng.nextDouble() * 0.45;
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextDouble() >= walls;
        }
        GridMap map = new GridMap("random", w, h, passable);
        int[] free = new int[map.freeCells()];
        int k = 0;
        for (int c = 0; c < map.cells(); c++) {
            if (map.isPassable(c)) {
                free[k++] = c;
            }
        }
        Goals.shuffle(free, k, rng);
        int agents = Math.min(k, 1 + rng.nextInt(40));
        int m = agents == 1 ? 1 : 1 + rng.nextInt(agents - 1);
        int n = Math.min(agents - m + rng.nextInt(3), k - m);
        // the attackers' starts are not read by these strategies
        return new DefenderView(map, Arrays.copyOfRange(free, m, m + n), new int[0], Arrays.copyOfRange(free, 0, m));
    }

    /** Greedy's goals and distances and strict greedy's goals are those of the field-per-target rules. */
    private static void assertLikeTheReferences(DefenderView v, String what) {
        Allocation g = Strategies.create("greedy", Params.empty()).allocate(v, new SplittableRandom(1));
        int[] dists = new int[Math.min(v.defenders(), v.targetCount())];
        int[] ref = referenceGreedy(v, dists);
        assertArrayEquals(ref, Arrays.copyOf(g.goals(), ref.length), "greedy, " + what);
        for (int d = 0; d < ref.length; d++) {
            String note = g.explanation().get(d);
            assertTrue(note.startsWith("defender " + d + " ") && note.endsWith(" " + Goals.distanceNote(dists[d])),
                    "greedy, " + what + ": " + note);
        }
        Allocation s = Strategies.create("strict-greedy", Params.empty()).allocate(v, new SplittableRandom(1));
        int[] refS = referenceStrict(v);
        for (int d = 0; d < v.defenders(); d++) {
            if (refS[d] >= 0) {
                assertEquals(refS[d], s.goals()[d], "strict-greedy, " + what + ", defender " + d);
            }
        }
    }

    @Test
    void sameGoalsAsTheFieldPerTargetRules() {
        SplittableRandom rng = new SplittableRandom(19);
        for (int round = 0; round < 400; round++) {
            DefenderView v = randomView(rng);
            assertLikeTheReferences(v, "round " + round);
        }
    }

    @Test
    void sameGoalsWithTargetsInOneAreaAndManyDefenders() {
        // as the paper's instances: targets packed in a rectangle, defenders elsewhere, so that the nearest
        // free target recedes with every target taken and the searches aim again at the free ones
        SplittableRandom rng = new SplittableRandom(23);
        for (int round = 0; round < 60; round++) {
            int w = 20 + rng.nextInt(50);
            int h = 20 + rng.nextInt(50);
            double walls = rng.nextDouble() * 0.3;
            boolean[] passable = new boolean[w * h];
            for (int c = 0; c < passable.length; c++) {
                passable[c] = rng.nextDouble() >= walls;
            }
            GridMap map = new GridMap("random", w, h, passable);
            int x0 = rng.nextInt(w - 8);
            int y0 = rng.nextInt(h - 8);
            int[] inside = new int[64];
            int[] outside = new int[map.cells()];
            int ki = 0;
            int ko = 0;
            for (int c = 0; c < map.cells(); c++) {
                if (!map.isPassable(c)) {
                    continue;
                }
                if (map.x(c) >= x0 && map.x(c) < x0 + 8 && map.y(c) >= y0 && map.y(c) < y0 + 8) {
                    inside[ki++] = c;
                } else {
                    outside[ko++] = c;
                }
            }
            Goals.shuffle(inside, ki, rng);
            Goals.shuffle(outside, ko, rng);
            int m = Math.max(1, ki - rng.nextInt(8));
            int n = Math.min(ko, m + rng.nextInt(5) - 2);
            DefenderView v = new DefenderView(map, Arrays.copyOf(outside, Math.max(0, n)), new int[0], Arrays.copyOf(inside, m));
            assertLikeTheReferences(v, "round " + round);
        }
    }

    @Test
    void noDistanceFieldPerTarget() {
        // 300 targets on a 300 x 300 map: one field per target would be 300 x 360 kB; none may be cached
        SplittableRandom rng = new SplittableRandom(5);
        boolean[] open = new boolean[300 * 300];
        Arrays.fill(open, true);
        GridMap map = new GridMap("open", 300, 300, open);
        int[] cells = new int[map.cells()];
        for (int c = 0; c < cells.length; c++) {
            cells[c] = c;
        }
        Goals.shuffle(cells, cells.length, rng);
        DefenderView v = new DefenderView(map, Arrays.copyOfRange(cells, 300, 600), new int[0], Arrays.copyOf(cells, 300));
        for (String s : new String[] {"greedy", "strict-greedy"}) {
            Strategies.create(s, Params.empty()).allocate(v, new SplittableRandom(1));
            assertEquals(0, map.distances().cachedCount(), s);
        }
    }

    @Test
    void longDistancesNeedSeveralRounds() {
        // a corridor of 200 cells: the only target is far beyond the first radius of strict greedy
        StringBuilder row = new StringBuilder("0");
        row.append(".".repeat(198)).append('t');
        Drawing d = Drawing.of(row.toString(), "1" + "@".repeat(199));
        DefenderView v = d.view();
        assertEquals(referenceStrict(v)[0], Strategies.create("strict-greedy", Params.empty())
                .allocate(v, new SplittableRandom(1)).goals()[0]);
        assertEquals("pair 1: defender 0 at (0,0) -> target (199,0) (distance 199)",
                Strategies.create("strict-greedy", Params.empty()).allocate(v, new SplittableRandom(1)).explanation().get(0));
    }
}
