package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/** Planning around team-mates that stand on their goals (move.avoidSettled). */
class SettledTeamMatesTest {
    @Test
    void anAttackerRoutesAroundAnArrivedTeamMateAtOnce() {
        // Attacker 0 arrives on (3,1) in step 1, sitting in the short way of attacker 1, which starts at
        // (1,1) and aims at (5,1). Planning around it, attacker 1 takes the long way without waiting.
        Instance base = Drawing.of("@@@@@@@", "@.....@", "@.@@@.@", "@.....@", "@@@@@@@").instance(1);
        GridMap map = base.map();
        Instance inst = new Instance(map, new int[] {map.cell(2, 1), map.cell(1, 1)},
                new int[] {map.cell(3, 1), map.cell(5, 1)}, new int[0], 30);
        RunResult avoid = new Simulation(inst, FixedGoals.stay(), 1).recording(true).run();
        assertEquals(List.of(), RunValidator.check(inst, avoid.trajectory()));
        assertEquals(2, avoid.arrived());
        // the long way round the wall, (1,1) down to (1,3), along to (5,3) and up to (5,1), is 8 moves;
        // allow two steps of jostling with attacker 0 at the start
        assertTrue(avoid.arrivalStep()[1] <= 10, "arrived at step " + avoid.arrivalStep()[1]);

        RunResult literal = new Simulation(inst, FixedGoals.stay(), 1).params(Params.empty().with("move.avoidSettled", "false"))
                .recording(true).run();
        assertEquals(List.of(), RunValidator.check(inst, literal.trajectory()));
        assertTrue(literal.arrivalStep()[1] == 0 || literal.arrivalStep()[1] > avoid.arrivalStep()[1],
                "planning through the settled team-mate costs the waits before local repair");
    }

    @Test
    void withoutDefendersNearlyEveryAttackerArrivesOnTheHouseMap() {
        GridMap map = GridMap.load(Path.of("maps", "orthogonal-rooms.map"));
        Placement p = new Placement(new Rect(1, 1, 20, 20), new Rect(1, 1, 20, 20), new Rect(50, 40, 69, 59));
        for (long seed = 1; seed <= 3; seed++) {
            Instance inst = InstanceGenerator.generate(map, p, 100, 0, 150, seed);
            int avoid = new Simulation(inst, FixedGoals.stay(), seed).run().arrived();
            int literal = new Simulation(inst, FixedGoals.stay(), seed).params(Params.empty().with("move.avoidSettled", "false")).run().arrived();
            assertTrue(avoid >= 90, "seed " + seed + ": " + avoid + " arrived");
            assertTrue(avoid > literal, "seed " + seed + ": " + avoid + " vs " + literal + " planning through arrived team-mates");
        }
    }
}
