package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.sim.Simulation;
import org.junit.jupiter.api.Test;

/**
 * The budgets that switch bottleneck's path estimate ({@code bottleneck.searchBudget}) and multi-stage's
 * learning distances ({@code multi-stage.fieldBudget}) to their bounded-memory rules (issue 19): under the
 * budget nothing changes, above it the runs are valid and cache no field per target.
 */
class ScaleBudgetTest {

    private static GridMap randomMap(SplittableRandom rng, int wallPercent) {
        int w = 12 + rng.nextInt(14);
        int h = 8 + rng.nextInt(14);
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextInt(100) >= wallPercent;
        }
        return new GridMap("random", w, h, passable);
    }

    @Test
    void guidedPathsAreShortestValidAndCutExactlyWhereTheBfsIs() {
        SplittableRandom rng = new SplittableRandom(19);
        int checked = 0;
        int cut = 0;
        int differ = 0;
        for (int trial = 0; trial < 40; trial++) {
            GridMap map = randomMap(rng, 28);
            PathEstimator bfs = new PathEstimator(map, false);
            PathEstimator astar = new PathEstimator(map, true);
            assertTrue(astar.guided() && !bfs.guided());
            for (int r = 0; r < 3; r++) {
                int round = r;
                int[] all = new int[map.cells()];
                Arrays.setAll(all, c -> c);
                bfs.setForbidden(all, false);
                astar.setForbidden(all, false);
                int[] f = java.util.stream.IntStream.range(0, map.cells())
                        .filter(c -> map.isPassable(c) && rng.nextInt(100) < 8 * round).toArray();
                bfs.setForbidden(f, true);
                astar.setForbidden(f, true);
                for (int q = 0; q < 40; q++) {
                    int s = rng.nextInt(map.cells());
                    int g = rng.nextInt(map.cells());
                    if (!map.isPassable(s) || !map.isPassable(g)) {
                        continue;
                    }
                    int[] want = bfs.path(s, g);
                    int[] got = astar.path(s, g);
                    checked++;
                    if (want == null) {
                        assertNull(got, "A* found a path the BFS did not");
                        cut++;
                        continue;
                    }
                    assertEquals(want.length, got.length, "not a shortest path");
                    assertEquals(s, got[0]);
                    assertEquals(g, got[got.length - 1]);
                    for (int i = 1; i < got.length; i++) {
                        assertTrue(map.adjacent(got[i - 1], got[i]) && map.isPassable(got[i]));
                        assertFalse(astar.isForbidden(got[i]), "enters F");
                    }
                    if (!Arrays.equals(want, got)) {
                        differ++;
                    }
                }
            }
        }
        assertTrue(checked > 2000 && cut > 100, checked + " queries, " + cut + " cut");
        assertTrue(differ > 0, "the two rules never chose different shortest paths: the test would not tell them apart");
    }

    @Test
    void guidedSearchOnAnOpenMapExploresAboutThePathOnly() {
        // deterministic and the same on every call; on an open map the path hugs one straight run
        GridMap map = GridMap.fromRows("open", "..........", "..........", "..........", "..........");
        PathEstimator a = new PathEstimator(map, true);
        int[] p = a.path(map.cell(0, 0), map.cell(9, 3));
        assertEquals(13, p.length);
        a.path(map.cell(9, 3), map.cell(0, 0));
        assertEquals(Arrays.toString(p), Arrays.toString(a.path(map.cell(0, 0), map.cell(9, 3))));
        assertEquals(Arrays.toString(p), Arrays.toString(new PathEstimator(map, true).path(map.cell(0, 0), map.cell(9, 3))));
    }

    private static Instance rooms(long seed) {
        GridMap map = MinCutStrategyTest.twoRooms();
        Rect left = new Rect(1, 1, 12, 10);
        return InstanceGenerator.generate(map, new Placement(left, new Rect(1, 1, 12, 10), new Rect(14, 1, 24, 10)), 30, 8, 40, seed);
    }

    @Test
    void bottleneckAboveItsSearchBudgetStillClosesTheDoorAndSaysHow() {
        for (long seed = 1; seed <= 3; seed++) {
            Instance inst = rooms(seed);
            DefenderView view = new DefenderView(inst.map(), inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
            Allocation under = Strategies.create("bottleneck", Params.empty()).allocate(view, new SplittableRandom(seed));
            Allocation above = Strategies.create("bottleneck", Params.empty().with("bottleneck.searchBudget", "0"))
                    .allocate(view, new SplittableRandom(seed));
            String notes = String.join("\n", above.explanation());
            assertTrue(notes.contains("paths estimated by A*"), notes);
            assertFalse(String.join("\n", under.explanation()).contains("A*"));
            // the door of the two rooms is the bottleneck whichever shortest paths are estimated
            assertEquals(under.groups().stream().map(Arrays::toString).toList(),
                    above.groups().stream().map(Arrays::toString).toList(), notes);
            RunResult r = new Simulation(inst, Strategies.create("bottleneck", Params.empty().with("bottleneck.searchBudget", "0")),
                    seed).recording(true).run();
            assertEquals(List.of(), RunValidator.check(inst, r.trajectory()));
        }
    }

    @Test
    void bottleneckAtTheBudgetIsTheBfsRule() {
        // attackers x cells exactly at the budget still uses the BFS: same plan as the default
        Instance inst = rooms(5);
        long budget = (long) inst.attackers() * inst.map().cells();
        String a = PlanFile.format(new Simulation(inst, Strategies.create("bottleneck", Params.empty()), 5).recording(true).run());
        String b = PlanFile.format(new Simulation(inst, Strategies.create("bottleneck",
                Params.empty().with("bottleneck.searchBudget", Long.toString(budget))), 5).recording(true).run());
        assertEquals(a, b);
    }

    /** An open map with scattered single walls, so that Manhattan and BFS distances differ somewhere. */
    private static Instance open(long seed, int wallPercent) {
        SplittableRandom rng = new SplittableRandom(seed);
        int w = 24;
        int h = 16;
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextInt(100) >= wallPercent;
        }
        GridMap map = new GridMap("open", w, h, passable);
        return InstanceGenerator.generate(map, new Placement(new Rect(0, 0, 7, 15), new Rect(8, 0, 13, 15),
                new Rect(16, 0, 23, 15)), 20, 6, 40, seed);
    }

    private static String multiStage(Instance inst, long seed, String budget) {
        Params p = Params.empty().with("multi-stage.every", "3");
        if (budget != null) {
            p = p.with("multi-stage.fieldBudget", budget);
        }
        return PlanFile.format(new Simulation(inst, Strategies.create("multi-stage", p), seed).recording(true).run());
    }

    @Test
    void multiStageAboveItsFieldBudgetEqualsTheFieldsOnAnOpenMap() {
        // without walls the Manhattan distance is the BFS distance, so the runs must agree to the byte
        for (long seed = 1; seed <= 4; seed++) {
            Instance inst = open(seed, 0);
            assertEquals(multiStage(inst, seed, null), multiStage(inst, seed, "0"), "seed " + seed);
        }
    }

    /** Fields cached by multi-stage alone (no mover): allocate, then a few steps of attackers walking right. */
    private static int fieldsCachedByMultiStage(Instance inst, String budget) {
        DefenderView view = new DefenderView(inst.map(), inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
        Strategy st = Strategies.create("multi-stage", Params.empty().with("multi-stage.every", "2")
                .with("multi-stage.fieldBudget", budget));
        int[] goals = st.allocate(view, new SplittableRandom(1)).goals();
        int[] attackers = inst.attackerStarts();
        GridMap map = inst.map();
        for (int step = 1; step <= 6; step++) {
            int[] next = attackers.clone();
            for (int a = 0; a < next.length; a++) {
                int right = next[a] + 1;
                if (map.x(next[a]) + 1 < map.width() && map.isPassable(right)) {
                    next[a] = right;
                }
            }
            attackers = next;
            int[] g = st.reallocate(new Observation(view, step, attackers, inst.defenderStarts(), goals));
            if (g != null) {
                goals = g;
            }
        }
        return map.distances().cachedCount();
    }

    @Test
    void multiStageAboveItsFieldBudgetIsValidAndCachesNoFieldPerTarget() {
        for (long seed = 1; seed <= 4; seed++) {
            Instance inst = open(seed, 20);
            assertEquals(0, fieldsCachedByMultiStage(inst, "0"), "a field per target was cached above the budget");
            assertEquals(inst.attackers(), fieldsCachedByMultiStage(open(seed, 20), Long.toString(1L << 26)),
                    "under the budget one field per target");
            RunResult r = new Simulation(inst, Strategies.create("multi-stage",
                    Params.empty().with("multi-stage.fieldBudget", "0")), seed).recording(true).run();
            assertEquals(List.of(), RunValidator.check(inst, r.trajectory()), "seed " + seed);
            assertEquals(multiStage(inst, seed, "0"), multiStage(inst, seed, "0"), "rerun differs");
        }
    }

    @Test
    void theBudgetsAreRunParametersWithTheirDefaults() {
        assertEquals(1L << 26, StrategySettings.Bottleneck.DEFAULTS.searchBudget());
        assertEquals(1L << 26, StrategySettings.MultiStage.DEFAULTS.fieldBudget());
        assertEquals(StrategySettings.MultiStage.DEFAULTS, StrategySettings.MultiStage.from(StrategySettings.MultiStage.DEFAULTS.toParams()));
        assertEquals(123L, StrategySettings.Bottleneck.from(Params.empty().with("bottleneck.searchBudget", "123")).searchBudget());
        org.junit.jupiter.api.Assertions.assertThrows(org.areaprotection.InputException.class,
                () -> StrategySettings.MultiStage.from(Params.empty().with("multi-stage.fieldBudget", "-1")));
    }
}
