package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.FixedGoals;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.testing.Drawing;
import org.junit.jupiter.api.Test;

/** Each attacker strategy's mechanism on hand-drawn maps, with exact outcomes, and the view's limits. */
class AttackerStrategiesTest {

    private static RunResult play(Instance inst, String attackers, FixedGoals defence) {
        return new Simulation(inst, defence, 1).attackers(AttackerStrategies.create(attackers, Params.empty())).recording(true).run();
    }

    /**
     * A defender standing still shuts each attacker out of the target it was given (the first
     * {@code a} aims at the first {@code t}), while each can reach the other's: fixed attackers wait for
     * good, reassign swaps the targets at step 1 and both arrive by their shortest ways.
     */
    @Test
    void reassignHandsAShutOutTargetToAnAttackerThatCanReachIt() {
        Instance inst = Drawing.of("t.d.a.t",
                "@.@@@@@",
                "a......").instance(20);
        GridMap map = inst.map();
        RunResult fixed = play(inst, "fixed", FixedGoals.stay());
        assertEquals(0, fixed.arrived());
        RunResult re = play(inst, "reassign", FixedGoals.stay());
        assertEquals(2, re.arrived());
        assertEquals(map.cell(6, 0), re.attackerTargets()[0], "the attacker at (4,0) takes the target on its side");
        assertEquals(map.cell(0, 0), re.attackerTargets()[1], "the attacker below takes the one it can reach");
        assertArrayEquals(new int[] {2, 4}, re.arrivalStep());
        assertEquals("reassign", re.attackerStrategy());
    }

    private static void assertArrayEquals(int[] want, int[] got) {
        assertEquals(Arrays.toString(want), Arrays.toString(got));
    }

    /**
     * One attacker has arrived on the target nearest the others; a re-matching never gives that target
     * again, and gives each free target to one attacker: the two free attackers split the two free
     * targets by least total distance.
     */
    @Test
    void reassignNeverGivesACapturedTargetNorOneTargetTwice() {
        GridMap map = GridMap.fromRows("open", ".......", ".......", ".......");
        int m = 3;
        int[] targets = {map.cell(3, 1), map.cell(0, 0), map.cell(6, 2)};
        int[] cells = {map.cell(3, 1), map.cell(2, 1), map.cell(4, 1), map.cell(3, 0)}; // 3 attackers, 1 defender
        int[] assigned = targets.clone();
        int[] waypoints = {-1, -1, -1};
        int[] arrival = {5, 0, 0};
        int[] stuck = new int[m];
        int[] clock = {6};
        AttackerView view = new AttackerView(map, m, targets, cells, assigned, waypoints, arrival, stuck, clock);
        ReassignAttack re = new ReassignAttack(1, 1, 1, 1, false);
        re.start(view, new SplittableRandom(1));
        Orders orders = new Orders(assigned);
        re.rematch(view, orders);
        assertEquals(map.cell(3, 1), orders.target(0), "the arrived attacker keeps its target");
        // attacker 1 at (2,1) is nearer (0,0), attacker 2 at (4,1) nearer (6,2)
        assertEquals(map.cell(0, 0), orders.target(1));
        assertEquals(map.cell(6, 2), orders.target(2));
        // swap their starting targets: the matching swaps them back
        Orders swapped = new Orders(new int[] {map.cell(3, 1), map.cell(6, 2), map.cell(0, 0)});
        re.rematch(view, swapped);
        assertEquals(map.cell(0, 0), swapped.target(1));
        assertEquals(map.cell(6, 2), swapped.target(2));
    }

    /** Many random rooms: every re-matching is a permutation of the targets, checked by the simulation. */
    @Test
    void reassignStaysInjectiveOnCrowdedRuns() {
        for (long seed = 1; seed <= 6; seed++) {
            Instance inst = org.areaprotection.sim.InstanceGenerator.generate(Maps.ROOMS, Maps.PLACEMENT, 30, 15, 60, seed);
            RunResult r = new Simulation(inst, org.areaprotection.strategy.Strategies.create("greedy", Params.empty()), seed)
                    .attackers(new ReassignAttack(3, 2, 1, 1, false)).run();
            Set<Integer> seen = new HashSet<>();
            for (int t : r.attackerTargets()) {
                assertTrue(seen.add(t), "seed " + seed + ": a target given twice");
            }
            int[] sortedTargets = inst.attackerTargets();
            int[] got = r.attackerTargets().clone();
            Arrays.sort(sortedTargets);
            Arrays.sort(got);
            assertArrayEquals(sortedTargets, got);
            for (int a = 0; a < inst.attackers(); a++) {
                if (r.arrivalStep()[a] > 0) {
                    assertEquals(r.attackerTargets()[a], r.finalCells()[a], "an arrived attacker stands on its final target");
                }
            }
        }
    }

    /** The simulation refuses a strategy that gives one target to two attackers (the check can fail). */
    @Test
    void theSimulationRefusesABrokenAssignment() {
        Instance inst = Drawing.of("a.t.t.a").instance(5);
        AttackerStrategy twice = new AttackerStrategy() {
            @Override
            public String name() {
                return "twice";
            }

            @Override
            public void replan(AttackerView view, Orders orders) {
                orders.send(1, view.targetOf(0));
            }
        };
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> new Simulation(inst, FixedGoals.stay(), 1).attackers(twice).run());
        assertTrue(e.getMessage().contains("two attackers"), e.getMessage());
    }

    /**
     * Two corridors into the targets' room; a defender beside the near one, heading for its door. Detour's
     * attacker sees the guarded cells on its shortest way at step 1 and goes by the far corridor (its
     * waypoint (7,0) is the first cell from which every shortest way is the far one): 3 + 8 steps.
     * Fixed walks into the near door, meets the defender and has to walk all the way back.
     */
    @Test
    void detourTakesTheUnguardedDoor() {
        Instance inst = Drawing.of("....a.....",
                "@@@.@@@@.@",
                "@@@.@@@@.@",
                "@@@.d@@@.@",
                ".....t....").instance(40);
        GridMap map = inst.map();
        FixedGoals toTheDoor = new FixedGoals(map.cell(3, 1));
        RunResult detour = play(inst, "detour", toTheDoor);
        RunResult fixed = play(inst, "fixed", toTheDoor);
        assertTrue(detour.attackerExplanation().stream().anyMatch(l -> l.contains("detours by (7,0)")), detour.attackerExplanation().toString());
        assertFalse(passes(detour, map.cell(3, 0)), "detour never goes towards the near door");
        assertTrue(passes(fixed, map.cell(3, 1)), "fixed enters the near door");
        assertEquals(11, detour.arrivalStep()[0]);
        assertEquals(15, fixed.arrivalStep()[0], "2 steps in, 13 back and round by the far corridor");
    }

    private static boolean passes(RunResult r, int cell) {
        for (int f = 0; f < r.trajectory().frames(); f++) {
            if (r.trajectory().cell(f, 0) == cell) {
                return true;
            }
        }
        return false;
    }

    /** With no defender near its way, detour does nothing: the run is fixed's, move for move. */
    @Test
    void detourWithoutGuardsIsFixed() {
        Instance inst = Drawing.of("a.........",
                "@@@.@@@@.@",
                ".........d",
                "..........",
                "...t......").instance(30);
        RunResult detour = play(inst, "detour", FixedGoals.stay());
        RunResult fixed = play(inst, "fixed", FixedGoals.stay());
        assertArrayEquals(fixed.arrivalStep(), detour.arrivalStep());
        for (int f = 0; f < fixed.trajectory().frames(); f++) {
            assertEquals(fixed.trajectory().cell(f, 0), detour.trajectory().cell(f, 0), "frame " + f);
        }
    }

    /**
     * The view is built from cells only: no constructor takes, no field holds and no method returns
     * anything of the defenders' strategy (allocations, goals, groups); and two runs whose defenders
     * stand on the same cells but aim at different goals give the attackers the same view.
     */
    @Test
    void theViewCannotReachTheDefendersGoals() {
        Set<Class<?>> allowed = Set.of(int.class, int[].class, boolean.class, GridMap.class);
        for (Field f : AttackerView.class.getDeclaredFields()) {
            assertTrue(allowed.contains(f.getType()), "field " + f.getName() + " of type " + f.getType());
            assertFalse(f.getName().toLowerCase().contains("goal"), f.getName());
        }
        for (Constructor<?> c : AttackerView.class.getConstructors()) {
            for (Class<?> p : c.getParameterTypes()) {
                assertTrue(allowed.contains(p), "constructor parameter " + p);
            }
        }
        for (Method m : AttackerView.class.getMethods()) {
            if (m.getDeclaringClass() != AttackerView.class || Modifier.isStatic(m.getModifiers())) {
                continue;
            }
            assertTrue(allowed.contains(m.getReturnType()), m.getName() + " returns " + m.getReturnType());
            assertFalse(m.getName().toLowerCase().contains("goal") || m.getName().toLowerCase().contains("group")
                    || m.getName().toLowerCase().contains("allocation"), m.getName());
        }
        // behaviour: what an attacker strategy records at step 1 is the same whatever the defenders aim at
        Instance inst = Drawing.of("a...d...t").instance(3);
        List<String> seenA = new java.util.ArrayList<>();
        List<String> seenB = new java.util.ArrayList<>();
        new Simulation(inst, new FixedGoals(inst.map().cell(0, 0)), 1).attackers(recorder(seenA)).run();
        new Simulation(inst, new FixedGoals(inst.map().cell(8, 0)), 1).attackers(recorder(seenB)).run();
        assertEquals(seenA.get(0), seenB.get(0), "step 1: same cells, so the same view");
        assertNotEquals(seenA.get(1), seenB.get(1), "step 2: the defender has moved, which the view shows");
    }

    private static AttackerStrategy recorder(List<String> seen) {
        return new AttackerStrategy() {
            @Override
            public String name() {
                return "recorder";
            }

            @Override
            public void replan(AttackerView v, Orders orders) {
                seen.add(v.step() + " " + v.attackerCell(0) + " " + v.defenderCell(0) + " " + v.targetOf(0) + " " + v.arrived(0));
            }
        };
    }

    @Test
    void unknownNamesAndBadValuesAreInputErrors() {
        InputException e = assertThrows(InputException.class, () -> AttackerStrategies.create("sneaky", Params.empty()));
        assertEquals("unknown attacker strategy 'sneaky' (known: fixed, reassign, detour)", e.getMessage());
        assertThrows(InputException.class, () -> AttackerStrategies.create("reassign", Params.empty().with("reassign.every", "0")));
        assertEquals(List.of("fixed", "reassign", "detour"), AttackerStrategies.names());
    }
}
