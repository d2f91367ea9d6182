package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;

/**
 * Two-sided runs, every defence against every attacker strategy, recorded and checked by the independent
 * plan checker (the plan's goals are the attackers' final targets); and {@code fixed} given explicitly is
 * the one-sided run, frame for frame.
 */
class TwoSidedPlansTest {
    private static final String[] ROWS = rows();
    private static final GridMap MAP = GridMap.fromRows("two-doors", ROWS);
    private static final Placement PLACEMENT = new Placement(new Rect(0, 0, 23, 5), new Rect(0, 9, 23, 11), new Rect(0, 12, 23, 17));

    private static String[] rows() {
        String[] rows = new String[18];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y == 8 ? "@@@@..@@@@@@@@@@@@..@@@@" : y == 3 ? "......@@@@@@@@@@@@......" : ".".repeat(24);
        }
        return rows;
    }

    @Test
    void everyPairOfStrategiesPassesTheIndependentChecker() {
        int pairs = 0;
        int adaptedTargets = 0;
        for (String defence : Strategies.names()) {
            for (String attack : AttackerStrategies.names()) {
                for (long seed = 1; seed <= 2; seed++) {
                    Instance inst = InstanceGenerator.generate(MAP, PLACEMENT, 24, 8, 60, seed);
                    RunResult r = new Simulation(inst, Strategies.create(defence, Params.empty()), seed)
                            .attackers(AttackerStrategies.create(attack, Params.empty())).recording(true).run();
                    String plan = PlanFile.format(r);
                    String what = defence + " vs " + attack + " seed " + seed;
                    assertEquals(List.of(), IndependentPlanChecker.check(plan, ROWS), what);
                    assertEquals(r.arrived(), IndependentPlanChecker.arrivedInLastLine(plan), what);
                    if (!java.util.Arrays.equals(inst.attackerTargets(), r.attackerTargets())) {
                        adaptedTargets++;
                    }
                }
                pairs++;
            }
        }
        assertEquals(Strategies.names().size() * AttackerStrategies.names().size(), pairs);
        assertTrue(adaptedTargets > 0, "some runs re-planned targets, so the check saw changed goals");
    }

    @Test
    void fixedGivenExplicitlyIsTheOneSidedRun() {
        for (String defence : List.of("greedy", "bottleneck", "multi-stage")) {
            Instance inst = InstanceGenerator.generate(MAP, PLACEMENT, 24, 8, 60, 3);
            RunResult one = new Simulation(inst, Strategies.create(defence, Params.empty()), 3).recording(true).run();
            RunResult two = new Simulation(inst, Strategies.create(defence, Params.empty()), 3)
                    .attackers(AttackerStrategies.create("fixed", Params.empty())).recording(true).run();
            assertEquals(PlanFile.format(one), PlanFile.format(two), defence);
            assertEquals("fixed", two.attackerStrategy());
        }
    }
}
