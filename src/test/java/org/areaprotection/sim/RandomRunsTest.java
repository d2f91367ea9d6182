package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.strategy.Strategy;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Slow;

/**
 * Hundreds of random instances, each run recorded and checked twice: by the library's validator and by
 * an independent checker of the plan text. Covers random obstacle maps, crowded rectangles and teams
 * crossing each other's way.
 */
@Slow
class RandomRunsTest {

    private static String[] randomRows(SplittableRandom rng, int w, int h, double obstacles) {
        String[] rows = new String[h];
        for (int y = 0; y < h; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < w; x++) {
                sb.append(rng.nextDouble() < obstacles ? '@' : '.');
            }
            rows[y] = sb.toString();
        }
        return rows;
    }

    private static void checkRun(Instance inst, Strategy strategy, long seed, String[] rows) {
        RunResult r = new Simulation(inst, strategy, seed).recording(true).run();
        List<String> problems = RunValidator.check(inst, r.trajectory());
        assertEquals(List.of(), problems, "seed " + seed);
        String plan = PlanFile.format(r);
        assertEquals(List.of(), IndependentPlanChecker.check(plan, rows), "seed " + seed);
        assertEquals(r.arrived(), IndependentPlanChecker.arrivedInLastLine(plan), "seed " + seed);
    }

    @Test
    void randomObstacleMaps() {
        SplittableRandom rng = new SplittableRandom(2024);
        int runs = 0;
        for (int i = 0; i < 150; i++) {
            int w = 8 + rng.nextInt(25);
            int h = 8 + rng.nextInt(25);
            String[] rows = randomRows(rng, w, h, 0.1 + 0.25 * rng.nextDouble());
            GridMap map = GridMap.fromRows("random-" + i, rows);
            int free = map.freeCells();
            int m = 1 + rng.nextInt(Math.max(1, free / 4));
            int n = rng.nextInt(Math.max(1, free / 4));
            Rect whole = new Rect(0, 0, w - 1, h - 1);
            Instance inst = InstanceGenerator.generate(map, new Placement(whole, whole, whole), m, n, 10 + rng.nextInt(40), i);
            checkRun(inst, Strategies.create("greedy", Params.empty()), i, rows);
            runs++;
        }
        assertEquals(150, runs);
    }

    @Test
    void crowdedRectanglesAndCrossingTeams() {
        SplittableRandom rng = new SplittableRandom(7);
        for (int i = 0; i < 150; i++) {
            int w = 12 + rng.nextInt(20);
            int h = 12 + rng.nextInt(20);
            String[] rows = randomRows(rng, w, h, 0.05 + 0.15 * rng.nextDouble());
            GridMap map = GridMap.fromRows("crowd-" + i, rows);
            // attackers start on the left and aim right; defenders start on the right: the teams cross
            Rect left = new Rect(0, 0, w / 3, h - 1);
            Rect right = new Rect(w - 1 - w / 3, 0, w - 1, h - 1);
            int leftFree = left.freeCells(map).length;
            int rightFree = right.freeCells(map).length;
            // fill the rectangles almost completely: crowded starts, crowded targets
            int m = Math.max(1, Math.min(leftFree, rightFree) * (5 + rng.nextInt(5)) / 20);
            int n = Math.max(0, (rightFree - m) * rng.nextInt(10) / 10);
            Instance inst = InstanceGenerator.generate(map, new Placement(left, right, right), m, n, 30 + rng.nextInt(30), i);
            Strategy s = i % 2 == 0 ? Strategies.create("greedy", Params.empty()) : FixedGoals.stay();
            checkRun(inst, s, i, rows);
        }
    }

    @Test
    void theIndependentCheckerCatchesBrokenPlans() {
        String[] rows = {"...", "..."};
        String good = "map_file=x\nagents=2\nattackers=1\ndefenders=1\nsteps=1\nstarts=(0,0),(2,1)\ngoals=(1,0),(2,1)\n"
                + "solution=\n0:(0,0),(2,1),\n1:(1,0),(2,1),\n2:(1,0),(2,1),\n";
        assertEquals(List.of(), IndependentPlanChecker.check(good, rows));
        String wrongPhase = good.replace("1:(1,0),(2,1),", "1:(1,0),(1,1),");
        assertFalse(IndependentPlanChecker.check(wrongPhase, rows).isEmpty());
        String jump = good.replace("1:(1,0),(2,1),", "1:(2,0),(2,1),");
        assertFalse(IndependentPlanChecker.check(jump, rows).isEmpty());
    }
}
