package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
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
import org.areaprotection.testing.RepoFiles;
import org.junit.jupiter.api.Test;

/**
 * Whole runs on two rooms joined by a 2-cell door (the paper's motivating picture): 100 attackers in the
 * top room, the 100 targets and 10 defenders in the bottom one, the defenders nearer the door. Holding
 * the door keeps every attacker out; holding 10 of the 100 targets does not.
 */
class TwoRoomsRunTest {
    private static final GridMap MAP = twoRooms();
    private static final Placement PLACEMENT = new Placement(new Rect(0, 0, 29, 7), new Rect(10, 13, 19, 14),
            new Rect(0, 17, 29, 24));

    private static GridMap twoRooms() {
        String[] rows = new String[25];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y == 12 ? "@".repeat(14) + ".." + "@".repeat(14) : ".".repeat(30);
        }
        return GridMap.fromRows("two-rooms", rows);
    }

    /** The README's --explain example plays this map from its file. */
    @Test
    void theReadmesExampleFileIsThisMap() {
        GridMap file = GridMap.load(RepoFiles.file("maps/examples/two-rooms.map"));
        assertEquals(MAP.width(), file.width());
        assertEquals(MAP.height(), file.height());
        for (int c = 0; c < MAP.cells(); c++) {
            assertEquals(MAP.isPassable(c), file.isPassable(c), MAP.format(c));
        }
    }

    private static RunResult play(String strategy, long seed) {
        Instance inst = InstanceGenerator.generate(MAP, PLACEMENT, 100, 10, 150, seed);
        RunResult r = new Simulation(inst, Strategies.create(strategy, Params.empty()), seed).recording(true).run();
        List<String> problems = RunValidator.check(inst, r.trajectory());
        assertEquals(List.of(), problems, strategy + " seed " + seed);
        return r;
    }

    private static final int SEEDS = 5;

    @Test
    void bottleneckHoldsTheDoorAndNoAttackerArrives() {
        for (long seed = 1; seed <= SEEDS; seed++) {
            RunResult r = play("bottleneck", seed);
            assertEquals(1, r.allocation().groups().size(), r.allocation().explanation().toString());
            int[] door = r.allocation().groups().get(0).clone();
            java.util.Arrays.sort(door);
            assertEquals(java.util.Arrays.toString(new int[] {MAP.cell(14, 12), MAP.cell(15, 12)}), java.util.Arrays.toString(door));
            assertEquals(0, r.arrived(), "seed " + seed);
        }
    }

    /**
     * On average over the seeds most attackers arrive. Single runs can fall short: an attacker whose
     * target a defender already holds has no path, and by docs/model.md §4 waits where it stands, even in the
     * door, where it jams the attackers behind it (random, seed 2: 19 arrived).
     */
    @Test
    void greedyAndRandomLetMostAttackersIn() {
        for (String strategy : List.of("greedy", "random")) {
            int total = 0;
            for (long seed = 1; seed <= SEEDS; seed++) {
                RunResult r = play(strategy, seed);
                assertTrue(r.arrived() > 0, strategy + " seed " + seed);
                total += r.arrived();
            }
            assertTrue(total > 50 * SEEDS, strategy + ": " + total + " arrived over " + SEEDS + " seeds of 100 attackers");
        }
    }

    @Test
    void aRunIsAPureFunctionOfItsSeed() {
        String first = PlanFile.format(play("bottleneck", 2));
        String again = PlanFile.format(play("bottleneck", 2));
        assertEquals(first, again);
    }
}
