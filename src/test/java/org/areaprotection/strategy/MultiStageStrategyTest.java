package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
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
import org.areaprotection.testing.Drawing;

/** multi-stage: when it plans again, what it keeps, what it infers, and whole runs. */
class MultiStageStrategyTest {

    private static final String[] DOORS = {
            "@@@@@@@@@@@@@@@",
            "@a......@.....@",
            "@a.......d..t.@",
            "@a......@..t..@",
            "@a......@...t.@",
            "@a.......d....@",
            "@a......@.....@",
            "@@@@@@@@@@@@@@@"};

    private static String text(List<String> notes) {
        return String.join("\n", notes);
    }

    @Test
    void defendersOnAStillUsefulCutKeepIt() {
        Drawing s = Drawing.of(DOORS);
        MultiStageStrategy ms = new MultiStageStrategy(new StrategySettings.MultiStage(2, 100, 2, 0));
        DefenderView view = s.view();
        int[] goals = ms.allocate(view, new SplittableRandom(1)).goals();
        int[] attackers = s.attackers().clone();
        for (int i = 0; i < attackers.length; i++) {
            attackers[i] += 1; // everybody one step right
        }
        assertNull(ms.reallocate(new Observation(view, 1, attackers, s.defenders(), goals)));
        assertEquals(0, ms.replans(), "no event at step 1");
        // step 2: the periodic plan; the defenders stand on the doors, which are still the cut
        assertNull(ms.reallocate(new Observation(view, 2, attackers, goals, goals)));
        assertEquals(1, ms.replans());
        String notes = text(ms.lastNotes());
        assertTrue(notes.contains("stage 2 at step 2: every 2 steps"), notes);
        assertTrue(notes.contains("defender 0 keeps cut cell (8,2)") && notes.contains("defender 1 keeps cut cell (8,5)"), notes);
    }

    @Test
    void anAttackerInsideTheSealedAreaTriggersANewPlanThatDealsWithIt() {
        Drawing s = Drawing.of(DOORS);
        MultiStageStrategy ms = new MultiStageStrategy(new StrategySettings.MultiStage(0, 100, 2, 0));
        DefenderView view = s.view();
        int[] goals = ms.allocate(view, new SplittableRandom(1)).goals();
        int[] attackers = s.attackers().clone();
        attackers[0] = s.cell(12, 1); // got past the doors, next to the target (12,2)
        int[] next = ms.reallocate(new Observation(view, 1, attackers, s.defenders(), goals));
        String notes = text(ms.lastNotes());
        assertTrue(notes.contains("attacker 0 at (12,1) is inside the sealed area"), notes);
        assertNotNull(next, notes);
        // The intruder is one move from (12,2): no defender beats it there, but targets can always be
        // held, and holding that target plus the two doors is a cut of 3 > 2 defenders. So the plan must
        // seal what it can; whatever it is, the goals stay distinct and on free cells.
        assertEquals(2, next.length);
        assertTrue(next[0] != next[1]);
        assertTrue(notes.contains("too few defenders"), notes);
    }

    @Test
    void aStuckDefenderTriggersANewPlan() {
        Drawing s = Drawing.of(DOORS);
        MultiStageStrategy ms = new MultiStageStrategy(new StrategySettings.MultiStage(0, 2, 2, 0));
        DefenderView view = s.view();
        int[] goals = ms.allocate(view, new SplittableRandom(1)).goals();
        int[] far = {s.cell(13, 6), s.cell(13, 1)}; // both defenders away from their doors, not moving
        assertNull(ms.reallocate(new Observation(view, 1, s.attackers(), far, goals)));
        assertNull(ms.reallocate(new Observation(view, 2, s.attackers(), far, goals)));
        ms.reallocate(new Observation(view, 3, s.attackers(), far, goals));
        assertEquals(1, ms.replans());
        assertTrue(text(ms.lastNotes()).contains("defender 0 bound for cut cell (8,2) stuck at (13,6) for 2 steps"), text(ms.lastNotes()));
    }

    @Test
    void attackersMovesNarrowTheTargetsToSeal() {
        // One attacker in a corridor between two targets, one defender in an alcove behind it. At t = 0
        // it can seal only one target and takes the lower cell, (1,1); after the attacker walked right
        // three times only (15,1) is still a likely target, and the plan seals that one.
        Drawing s = Drawing.of(
                "@@@@@@@@@@@@@@@@@",
                "@t......a......t@",
                "@@@@@@@@d@@@@@@@@",
                "@@@@@@@@@@@@@@@@@");
        MultiStageStrategy ms = new MultiStageStrategy(new StrategySettings.MultiStage(3, 100, 0, 0));
        DefenderView view = s.view();
        Allocation first = ms.allocate(view, new SplittableRandom(1));
        assertArrayEquals(new int[] {s.cell(1, 1)}, first.goals(), text(first.explanation()));
        int[] goals = first.goals();
        for (int step = 1; step <= 3; step++) {
            int[] next = ms.reallocate(new Observation(view, step, new int[] {s.cell(8 + step, 1)}, s.defenders(), goals));
            if (step < 3) {
                assertNull(next);
            } else {
                assertArrayEquals(new int[] {s.cell(15, 1)}, next, text(ms.lastNotes()));
            }
        }
        assertTrue(text(ms.lastNotes()).contains("sealing all 1 targets"), text(ms.lastNotes()));
    }

    /** Wraps multi-stage to check every reallocation as it happens. */
    private static final class Checked implements Strategy {
        final MultiStageStrategy inner;
        final List<int[]> changes = new ArrayList<>();
        GridMap map;

        Checked(Params p) {
            inner = new MultiStageStrategy(StrategySettings.MultiStage.from(p));
        }

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public Allocation allocate(DefenderView view, SplittableRandom rng) {
            map = view.map();
            return inner.allocate(view, rng);
        }

        @Override
        public boolean reallocates() {
            return true;
        }

        @Override
        public int[] reallocate(Observation now) {
            int[] g = inner.reallocate(now);
            if (g != null) {
                assertEquals(now.defenderCells().length, g.length);
                boolean[] used = new boolean[map.cells()];
                for (int c : g) {
                    assertTrue(map.isPassable(c), "goal on a wall at step " + now.step());
                    assertTrue(!used[c], "two defenders sent to " + map.format(c) + " at step " + now.step());
                    used[c] = true;
                }
                changes.add(g);
            }
            return g;
        }
    }

    /** Two rooms joined by a two-cell door; attackers and defenders start together in the left room. */
    private static Instance overlap(long seed) {
        GridMap map = MinCutStrategyTest.twoRooms();
        Rect left = new Rect(1, 1, 12, 10);
        return InstanceGenerator.generate(map, new Placement(left, left, new Rect(14, 1, 24, 10)), 30, 8, 60, seed);
    }

    @Test
    void reallocationsKeepGoalsInjectiveAndTheRunsValid() {
        int changes = 0;
        for (long seed = 1; seed <= 4; seed++) {
            Instance inst = overlap(seed);
            Checked st = new Checked(Params.empty().with(StrategySettings.MultiStage.EVERY.key(), "4"));
            RunResult r = new Simulation(inst, st, seed).recording(true).run();
            assertEquals(List.of(), RunValidator.check(inst, r.trajectory()), "seed " + seed);
            changes += st.changes.size();
        }
        assertTrue(changes >= 4, "multi-stage changed goals only " + changes + " times");
    }

    @Test
    void rerunsAreByteIdentical() {
        Instance inst = overlap(7);
        Params p = Params.empty().with(StrategySettings.MultiStage.EVERY.key(), "3");
        String a = PlanFile.format(new Simulation(inst, Strategies.create("multi-stage", p), 7).recording(true).run());
        String b = PlanFile.format(new Simulation(inst, Strategies.create("multi-stage", p), 7).recording(true).run());
        assertEquals(a, b);
    }

    @Test
    void sealsTheTwoRoomsDoorLikeMinCut() {
        for (long seed = 1; seed <= 3; seed++) {
            Instance inst = MinCutStrategyTest.twoRoomsInstance(30, 6, 60, seed);
            RunResult r = new Simulation(inst, Strategies.create("multi-stage", Params.empty()), seed).recording(true).run();
            assertEquals(List.of(), RunValidator.check(inst, r.trajectory()));
            assertEquals(0, r.arrived(), "seed " + seed);
        }
    }

    @Test
    void registeredWithItsParameters() {
        assertTrue(Strategies.names().contains("multi-stage"));
        assertEquals(List.of("multi-stage.every", "multi-stage.stuck", "multi-stage.slack", "multi-stage.raceMargin",
                "multi-stage.fieldBudget"),
                Strategies.entries().get("multi-stage").parameters().stream().map(org.areaprotection.Parameter::key).toList());
        assertTrue(Strategies.create("multi-stage", Params.empty()).reallocates());
    }
}
