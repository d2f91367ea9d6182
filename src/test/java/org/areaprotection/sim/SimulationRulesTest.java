package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/** The movement rules of docs/model.md §3 and §4 on hand-drawn cases with known outcomes. */
class SimulationRulesTest {

    private static RunResult play(Instance inst, long seed) {
        RunResult r = new Simulation(inst, FixedGoals.stay(), seed).recording(true).run();
        assertEquals(List.of(), RunValidator.check(inst, r.trajectory()));
        return r;
    }

    @Test
    void anAttackerNeverPassesADoorHeldByADefender() {
        Instance inst = Drawing.of(
                "@@@@@@@@@@@",
                "@a...@...t@",
                "@....d....@",
                "@....@....@",
                "@@@@@@@@@@@").instance(60);
        for (long seed = 1; seed <= 5; seed++) {
            RunResult r = play(inst, seed);
            assertEquals(0, r.arrived());
            assertEquals(inst.defenderStart(0), r.finalCells()[1], "the defender holds the door");
        }
    }

    @Test
    void withTheDoorOpenTheAttackerArrivesOnTheShortestPath() {
        Instance inst = Drawing.of(
                "@@@@@@@@@@@",
                "@a...@...t@",
                "@.........@",
                "@d...@....@",
                "@@@@@@@@@@@").instance(20);
        RunResult r = play(inst, 1);
        assertEquals(1, r.arrived());
        assertEquals(10, r.arrivalStep()[0]); // 8 columns and 2 rows: (1,1) -> (9,1) through (5,2)
        assertEquals(20 - 10 + 1, r.capturedSteps());
        assertEquals(0, r.finalDistanceSum());
    }

    @Test
    void aTrainOfAttackersMovesTogether() {
        // Four attackers in a corridor, each aiming four cells ahead: all advance every step.
        Instance inst = Drawing.of(
                "aaaatttt").instance(4);
        RunResult r = play(inst, 3);
        assertEquals(4, r.arrived());
        for (int a = 0; a < 4; a++) {
            assertEquals(4, r.arrivalStep()[a], "attacker " + a);
        }
        // After the first attackers' phase every attacker has moved one cell right.
        assertArrayEquals(new int[] {1, 2, 3, 4}, r.trajectory().frame(1));
    }

    @Test
    void twoAgentsFacingInACorridorNeverSwap() {
        // In a 1-wide corridor attacker 0 wants the far right and attacker 1 the far left: they can only swap.
        Instance base = Drawing.of("@@@@@@", "......", "@@@@@@").instance(30);
        var map = base.map();
        Instance two = new Instance(map, new int[] {map.cell(2, 1), map.cell(3, 1)},
                new int[] {map.cell(5, 1), map.cell(0, 1)}, new int[0], 30);
        RunResult r = play(two, 1);
        assertEquals(0, r.arrived());
        assertArrayEquals(new int[] {map.cell(2, 1), map.cell(3, 1)}, r.finalCells());
    }

    @Test
    void arrivedAttackersStayAndTheScoreCountsThem() {
        Instance inst = Drawing.of(
                "a.t",
                "a.t").instance(10);
        RunResult r = play(inst, 2);
        assertEquals(2, r.arrived());
        for (int f = 4; f < r.trajectory().frames(); f++) {
            assertEquals(inst.attackerTarget(0), r.trajectory().cell(f, 0));
            assertEquals(inst.attackerTarget(1), r.trajectory().cell(f, 1));
        }
        assertEquals(r.summaryLine(), "result arrived=2 attackers=2 defenders=0 steps=10");
    }

    @Test
    void localRepairFindsTheWayRoundAWaitingTeamMate() {
        // A team-mate (already arrived) sits in the short corridor; the attacker plans through it
        // (own team is ignored), waits, then repairs around the block.
        Instance inst = Drawing.of(
                "@@@@@@@@",
                "@a.t...@",
                "@.@@@@.@",
                "@......@",
                "@@@@@@@@").instance(40);
        // attacker 0 aims at (3,1) and is already next to ... give the second attacker a target behind it
        Instance two = new Instance(inst.map(), new int[] {inst.map().cell(1, 1), inst.map().cell(3, 1)},
                new int[] {inst.map().cell(5, 1), inst.map().cell(2, 1)}, new int[0], 40);
        RunResult r = play(two, 4);
        assertEquals(2, r.arrived(), "both reach their targets, one by the long way round");
    }
}
