package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;

/**
 * Runs borrow their per-cell arrays from the map's scratch pool. Whatever earlier runs left in them, a
 * run's plan must be the one a fresh map gives, byte for byte.
 */
class ScratchReuseTest {
    private static final String[] ROWS = {
        "..........@.........",
        "..........@.........",
        "....@@@...@...@@@...",
        "....@.............@.",
        "....@....@@@@.....@.",
        "..........@.........",
        "@@@@..@@..@..@@..@@@",
        "....................",
        "..@@@@....@@@@......",
        "....................",
    };

    private static Instance instance(GridMap map, int m, int n, long seed) {
        Rect left = new Rect(0, 0, 9, 5);
        Rect right = new Rect(11, 0, 19, 9);
        Rect bottom = new Rect(0, 7, 19, 9);
        return InstanceGenerator.generate(map, new Placement(left, bottom, right), m, n, 60, seed);
    }

    private static String plan(Instance inst, String strategy, long seed) {
        return PlanFile.format(new Simulation(inst, Strategies.create(strategy, Params.empty()), seed).recording(true).run());
    }

    @Test
    void reusedArraysGiveTheSamePlansAsFreshOnes() {
        GridMap shared = GridMap.fromRows("shared", ROWS);
        int checked = 0;
        for (String strategy : List.of("random", "greedy", "bottleneck", "min-cut", "multi-stage")) {
            for (long seed = 1; seed <= 4; seed++) {
                int m = 8 + (int) seed * 3;
                int n = 4 + (int) seed * 2;
                String onShared = plan(instance(shared, m, n, seed), strategy, seed);
                GridMap fresh = GridMap.fromRows("shared", ROWS);
                String onFresh = plan(instance(fresh, m, n, seed), strategy, seed);
                assertEquals(onFresh, onShared, strategy + " seed " + seed + " after " + checked + " runs on the shared map");
                checked++;
            }
        }
        assertEquals(20, checked);
    }

    @Test
    void twoMoversAliveAtOnceOnOneMapDoNotShareArrays() {
        GridMap map = GridMap.fromRows("shared", ROWS);
        Instance a = instance(map, 10, 6, 1);
        Instance b = instance(map, 12, 8, 2);
        String aAlone = plan(a, "greedy", 1);
        String bAlone = plan(b, "greedy", 2);
        // interleave two runs step by step through the public mover API
        org.areaprotection.move.Mover ma = mover(a);
        org.areaprotection.move.Mover mb = mover(b);
        for (int t = 0; t < 30; t++) {
            ma.movePhase(org.areaprotection.move.Team.ATTACKERS);
            mb.movePhase(org.areaprotection.move.Team.ATTACKERS);
            ma.movePhase(org.areaprotection.move.Team.DEFENDERS);
            mb.movePhase(org.areaprotection.move.Team.DEFENDERS);
        }
        org.areaprotection.move.Mover ca = mover(a);
        org.areaprotection.move.Mover cb = mover(b);
        for (int t = 0; t < 30; t++) {
            ca.movePhase(org.areaprotection.move.Team.ATTACKERS);
            ca.movePhase(org.areaprotection.move.Team.DEFENDERS);
        }
        for (int t = 0; t < 30; t++) {
            cb.movePhase(org.areaprotection.move.Team.ATTACKERS);
            cb.movePhase(org.areaprotection.move.Team.DEFENDERS);
        }
        for (int i = 0; i < a.agents(); i++) {
            assertEquals(ca.cellOf(i), ma.cellOf(i), "run a, agent " + i);
        }
        for (int i = 0; i < b.agents(); i++) {
            assertEquals(cb.cellOf(i), mb.cellOf(i), "run b, agent " + i);
        }
        ma.release();
        mb.release();
        ca.release();
        cb.release();
        assertEquals(aAlone, plan(a, "greedy", 1));
        assertEquals(bAlone, plan(b, "greedy", 2));
    }

    private static org.areaprotection.move.Mover mover(Instance inst) {
        int[] goals = new int[inst.agents()];
        for (int i = 0; i < inst.attackers(); i++) {
            goals[i] = inst.attackerTarget(i);
        }
        for (int d = 0; d < inst.defenders(); d++) {
            goals[inst.attackers() + d] = inst.attackerTarget(d % inst.attackers());
        }
        // defenders head for attackers' targets, a crowded case
        return org.areaprotection.move.Mover.lraStar(inst.map(), inst.attackers(), inst.starts(), goals,
                org.areaprotection.move.MoverSettings.DEFAULTS, new java.util.SplittableRandom(9));
    }
}
