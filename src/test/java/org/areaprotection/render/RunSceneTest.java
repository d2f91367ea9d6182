package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.RunResult;
import org.junit.jupiter.api.Test;

class RunSceneTest {
    @Test
    void keptStepsAreEveryKthStepAndAlwaysTheLast() {
        RunScene ten = RunScene.of(Fixtures.run(10));
        assertArrayEquals(new int[] {0, 3, 6, 9, 10}, ten.keptSteps(3));
        assertArrayEquals(new int[] {0, 5, 10}, ten.keptSteps(5));
        assertArrayEquals(new int[] {0, 10}, ten.keptSteps(10));
        assertArrayEquals(new int[] {0, 10}, ten.keptSteps(99));
        assertArrayEquals(new int[] {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, ten.keptSteps(1));
        assertArrayEquals(new int[] {0}, RunScene.of(Fixtures.run(0)).keptSteps(4));
        assertThrows(IllegalArgumentException.class, () -> ten.keptSteps(0));
    }

    @Test
    void runningScoreFollowsTheRecordedArrivals() {
        RunResult r = Fixtures.run(20);
        RunScene scene = RunScene.of(r);
        assertEquals(20, scene.steps());
        for (int s = 0; s <= 20; s++) {
            assertEquals(r.arrivedBy(s), scene.arrivedBy(s), "step " + s);
        }
        assertTrue(r.arrived() > 0);
        assertThrows(IllegalArgumentException.class, () -> scene.arrivedBy(21));
        assertThrows(IllegalArgumentException.class, () -> scene.cell(-1, 0));
    }

    @Test
    void aPlanWrittenByARunGivesTheSameScene() {
        RunResult r = Fixtures.run(15);
        GridMap map = Fixtures.map();
        PlanFile.Plan plan = PlanFile.parse("p.plan", List.of(PlanFile.format(r).split("\n")), map);
        RunScene fromRun = RunScene.of(r);
        RunScene fromPlan = RunScene.of(map, plan, "p.plan");
        assertArrayEquals(fromRun.targets(), fromPlan.targets());
        assertArrayEquals(fromRun.defenderGoals(), fromPlan.defenderGoals());
        assertEquals(fromRun.trajectory().frames(), fromPlan.trajectory().frames());
        for (int f = 0; f < fromRun.trajectory().frames(); f++) {
            assertArrayEquals(fromRun.trajectory().frame(f), fromPlan.trajectory().frame(f));
        }
    }

    /** The plan of a 15-step run, as lines, to be broken by the tests below. */
    private static List<String> planLines() {
        return new ArrayList<>(Arrays.asList(PlanFile.format(Fixtures.run(15)).split("\n")));
    }

    private static InputException refused(List<String> lines) {
        GridMap map = Fixtures.map();
        return assertThrows(InputException.class,
                () -> RunScene.of(map, PlanFile.parse("p.plan", lines, map), "p.plan"));
    }

    @Test
    void aMoveThatBreaksTheRulesIsRefusedNamingItsLine() {
        List<String> lines = planLines();
        // configuration 5 (line 14): teleport attacker 0 to the far corner, which no rule allows
        String line = lines.get(13);
        int colon = line.indexOf(':');
        int firstClose = line.indexOf(')');
        lines.set(13, line.substring(0, colon + 1) + "(19,9)" + line.substring(firstClose + 1));
        InputException e = refused(lines);
        assertTrue(e.getMessage().startsWith("p.plan:14: "), e.getMessage());
        assertTrue(e.getMessage().contains("attacker 0 jumped"), e.getMessage());
    }

    @Test
    void aDefenderMovingInTheAttackersPhaseIsRefused() {
        List<String> lines = planLines();
        // line 10 is configuration 1 (after the attackers' phase of step 1): give it configuration 2's defenders
        String[] one = lines.get(9).split("\\),");
        String[] two = lines.get(10).split("\\),");
        assertEquals(one.length, two.length);
        StringBuilder sb = new StringBuilder();
        boolean changed = false;
        for (int i = 0; i < one.length; i++) {
            String pair = i < 4 ? one[i] : two[i].replaceFirst("^2:", "1:");
            changed |= i >= 4 && !pair.equals(one[i]);
            sb.append(pair).append(i < one.length - 1 || lines.get(9).endsWith("),") ? ")," : "");
        }
        assertTrue(changed, "the fixture's defenders move in step 1");
        lines.set(9, sb.toString());
        InputException e = refused(lines);
        assertTrue(e.getMessage().startsWith("p.plan:10: "), e.getMessage());
        assertTrue(e.getMessage().contains("moved in the attackers' phase"), e.getMessage());
    }

    @Test
    void badStartsAndGoalsAreRefusedNamingTheirLine() {
        List<String> lines = planLines();
        String starts = lines.get(5);
        String firstPair = starts.substring(starts.indexOf('('), starts.indexOf(')') + 1);
        String second = starts.substring(starts.indexOf("),(") + 2, starts.indexOf(')', starts.indexOf("),(") + 2) + 1);
        lines.set(5, starts.replaceFirst("\\Q" + second + "\\E", firstPair));
        InputException e = refused(lines);
        assertTrue(e.getMessage().startsWith("p.plan:6: "), e.getMessage());

        List<String> wall = planLines();
        wall.set(6, wall.get(6).replaceFirst("^goals=\\([0-9]+,[0-9]+\\)", "goals=(10,0)")); // (10,0) is a wall
        InputException w = refused(wall);
        assertTrue(w.getMessage().startsWith("p.plan:7: ") && w.getMessage().contains("obstacle"), w.getMessage());

        List<String> frame0 = planLines();
        frame0.set(8, frame0.get(9).replaceFirst("^1:", "0:"));
        InputException f = refused(frame0);
        assertTrue(f.getMessage().startsWith("p.plan:9: "), f.getMessage());
    }
}
