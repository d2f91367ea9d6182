package org.areaprotection.prototype;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.instance.PrototypeFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.InputException;
import org.areaprotection.sim.Semantics;
import org.areaprotection.sim.Simulation;
import org.junit.jupiter.api.Test;

/** The committed cross-check set: the prototype's own per-round counts against ours under its semantics. */
class CrossCheckTest {
    static final Path DIR = Path.of("scenarios/crosscheck");

    static Instance instance(String name) {
        return PrototypeFile.load(DIR.resolve("instances").resolve(name + ".txt"));
    }

    static RunResult play(CrossCheckRuns.Row row, boolean recording) {
        return PrototypeRun.play(instance(row.instance()), Strategies.create(row.registryName(), Params.empty()),
                Params.empty(), 1, recording);
    }

    @Test
    void randomAndGreedyEqualThePrototypeRoundForRound() {
        List<String> differ = new ArrayList<>();
        int compared = 0;
        int crashed = 0;
        for (CrossCheckRuns.Row row : CrossCheckRuns.read(DIR.resolve("prototype-runs.csv"))) {
            if (row.strategy().equals("SIM")) {
                continue;
            }
            RunResult r = play(row, false);
            if (row.failure() != null) {
                crashed++;
                assertEquals("GRD", row.strategy());
                assertTrue(r.allocation().explanation().stream().anyMatch(l -> l.contains("NullPointerException")),
                        "our run completes and names the prototype's crash: " + r.allocation().explanation());
                continue;
            }
            compared++;
            for (int t = 1; t <= r.instance().steps(); t++) {
                if (r.arrivedBy(t) != row.after(t)) {
                    differ.add(row.instance() + " " + row.strategy() + " round " + t + ": prototype " + row.after(t) + ", ours " + r.arrivedBy(t));
                    break;
                }
            }
        }
        assertEquals(39, compared);
        assertEquals(1, crashed);
        assertEquals(List.of(), differ);
    }

    @Test
    void bottleneckEqualsThePrototypeWhereItsHashOrderDoesNotDecideAndSomeOrderReproducesTheRest() {
        int rows = 0;
        List<String> equal = new ArrayList<>();
        List<String> unexplained = new ArrayList<>();
        for (CrossCheckRuns.Row row : CrossCheckRuns.read(DIR.resolve("prototype-runs.csv"))) {
            if (!row.strategy().equals("SIM")) {
                continue;
            }
            rows++;
            RunResult r = play(row, false);
            if (TieExplorer.matches(r, row.perRound())) {
                equal.add(row.instance());
                continue;
            }
            TieExplorer.Outcome o = TieExplorer.explore(instance(row.instance()), row.perRound(), 50);
            if (o.ties() == 0 || o.choices() == null) {
                unexplained.add(row.instance() + " (" + o.ties() + " tied decisions, " + o.runs() + " runs)");
            }
        }
        assertEquals(20, rows);
        assertTrue(equal.size() >= 16, "SIM equal round for round on " + equal.size() + " of 20: " + equal);
        assertEquals(List.of(), unexplained);
    }

    @Test
    void shortcutsChangeNothingAndEveryPhaseKeepsTheMoveRules() {
        for (String name : List.of("ruins-separated-10-s1", "maze-32-32-2-separated-20-s2", "random-32-32-20-overlap-20-s2")) {
            for (String strategy : List.of("random", "greedy", "bottleneck")) {
                Instance inst = instance(name);
                RunResult fast = PrototypeRun.play(inst, Strategies.create(strategy, Params.empty()), Params.empty(), 1, true, true);
                RunResult slow = PrototypeRun.play(inst, Strategies.create(strategy, Params.empty()), Params.empty(), 1, true, false);
                assertArrayEquals(slow.arrivalStep(), fast.arrivalStep(), name + " " + strategy);
                assertArrayEquals(slow.finalCells(), fast.finalCells(), name + " " + strategy);
                assertEquals(List.of(), RunValidator.check(inst, fast.trajectory()), name + " " + strategy);
            }
        }
    }

    @Test
    void theLibraryChoosesTheModelByATypedSetting() {
        Instance inst = instance("empty-32-32-overlap-10-s1");
        RunResult direct = PrototypeRun.play(inst, Strategies.create("greedy", Params.empty()), Params.empty(), 3, false);
        RunResult viaSimulation = new Simulation(inst, Strategies.create("greedy", Params.empty()), 3)
                .semantics(Semantics.PROTOTYPE).run();
        assertArrayEquals(direct.arrivalStep(), viaSimulation.arrivalStep());
        RunResult standard = new Simulation(inst, Strategies.create("greedy", Params.empty()), 3).run();
        RunResult standardAgain = new Simulation(inst, Strategies.create("greedy", Params.empty()), 3)
                .semantics(Semantics.STANDARD).run();
        assertArrayEquals(standard.arrivalStep(), standardAgain.arrivalStep());
        assertArrayEquals(standard.finalCells(), standardAgain.finalCells());
    }

    @Test
    void aProgressListenerHearsEachRoundPlayedUnderThePrototypesModelAndChangesNothing() {
        for (String name : List.of("ruins-overlap-10-s1", "empty-32-32-overlap-10-s1")) {
            Instance inst = instance(name);
            List<Integer> heard = new ArrayList<>();
            RunResult r = new Simulation(inst, Strategies.create("greedy", Params.empty()), 3)
                    .semantics(Semantics.PROTOTYPE).afterEachStep(heard::add).run();
            // rounds 1..k in order: k is T, or the round after which the last attacker arrived
            int rounds = r.arrived() == inst.attackers() ? java.util.Arrays.stream(r.arrivalStep()).max().orElse(0) : inst.steps();
            assertEquals(java.util.stream.IntStream.rangeClosed(1, rounds).boxed().toList(), heard, name);
            RunResult silent = PrototypeRun.play(inst, Strategies.create("greedy", Params.empty()), Params.empty(), 3, false);
            assertArrayEquals(silent.arrivalStep(), r.arrivalStep(), name);
        }
    }

    @Test
    void settingsThePrototypeHasNotAreRefused() {
        Instance inst = instance("empty-32-32-overlap-10-s1");
        InputException e = org.junit.jupiter.api.Assertions.assertThrows(InputException.class, () -> new Simulation(inst,
                Strategies.create("random", Params.empty()), 1).params(Params.empty().with("move.repairAfter", "5"))
                .semantics(Semantics.PROTOTYPE).run());
        assertTrue(e.getMessage().contains("move.repairAfter"), e.getMessage());
        assertThrows(InputException.class, () -> Semantics.parse("protoype", "--semantics"));
        assertEquals(Semantics.PROTOTYPE, Semantics.parse("prototype", "--semantics"));
    }

    @Test
    void otherStrategiesAllocateAsUsualAndPlayUnderThePrototypesMovement() {
        Instance inst = instance("ruins-overlap-10-s1");
        for (String strategy : List.of("strict-greedy", "min-cut", "multi-stage")) {
            RunResult a = PrototypeRun.play(inst, Strategies.create(strategy, Params.empty()), Params.empty(), 4, true);
            RunResult b = PrototypeRun.play(inst, Strategies.create(strategy, Params.empty()), Params.empty(), 4, true);
            assertArrayEquals(a.arrivalStep(), b.arrivalStep(), strategy);
            assertEquals(List.of(), RunValidator.check(inst, a.trajectory()), strategy);
            assertTrue(a.allocation().explanation().stream().anyMatch(l -> l.contains("prototype's movement")), strategy);
        }
    }
}
