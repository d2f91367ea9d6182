package org.areaprotection.calibration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Progress;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Semantics;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Candidates that bring their own rectangles (the house family's rooms): they play with them, and a target
 * made from one rectangle selects the candidate that has it, on one and the same map.
 */
class CandidateAreasTest {
    /** 19 x 12, a wall down column 9 with a door at row 5; defenders start right by the door or far from it. */
    private static final String MAP = """
            type octile
            height 12
            width 19
            map
            @@@@@@@@@@@@@@@@@@@
            @........@........@
            @........@........@
            @........@........@
            @........@........@
            @.................@
            @........@........@
            @........@........@
            @........@........@
            @........@........@
            @........@........@
            @@@@@@@@@@@@@@@@@@@
            """;
    private static final String SCENARIO = """
            name = toy
            attackers = 8
            steps = 25
            seeds = 1..3
            ratios = 1:1
            strategies = random greedy
            placements = separated
            maps = rooms
            map.rooms.file = rooms.map
            map.rooms.separated.attackers = 1,1,4,10
            map.rooms.separated.defenders = 5,1,7,10
            map.rooms.separated.targets = 11,1,17,10
            """;
    private static final Rect NEAR = new Rect(10, 3, 11, 7);
    private static final Rect FAR = new Rect(16, 1, 17, 10);

    private static Candidate with(String label, GridMap map, Placement base, Rect defenders) {
        return new Candidate(label, map, "defenders at " + defenders, Map.of("separated", new Placement(base.attackers(), defenders,
                base.targets())));
    }

    private static Calibration.Result calibrate(Scenario s, List<Candidate> family, TargetTable target, Path out) throws Exception {
        return Calibration.run(new Calibration.Config(s, "rooms", family, target, List.of("RND", "GRD"), List.of(), new long[] {1, 2},
                1, new long[] {3}, 4, Semantics.PROTOTYPE), out, new ExperimentRunner.Options(2, false, 1, 1, Semantics.PROTOTYPE),
                (label, n) -> Progress.silent(n));
    }

    @Test
    void aCandidatesRectanglesReplaceTheScenariosAndATargetMadeFromOneSelectsIt(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Files.writeString(dir.resolve("toy.scenario"), SCENARIO);
        Scenario s = Scenario.load(dir.resolve("toy.scenario"));
        Cell cell = s.cells().get(0);
        GridMap map = s.map("rooms");
        Candidate near = with("near", map, cell.areas(), NEAR);
        Candidate far = with("far", map, cell.areas(), FAR);
        Candidate plain = new Candidate("plain", map, "the scenario's rectangles");
        assertEquals(NEAR, Calibration.on(near, cell).areas().defenders());
        assertEquals(cell.areas(), Calibration.on(plain, cell).areas());
        int[] nearStarts = Calibration.on(near, cell).instance(1).defenderStarts();
        for (int c : Calibration.on(far, cell).instance(1).defenderStarts()) {
            assertTrue(map.x(c) >= 16, "far defenders start in columns 16-17: " + map.format(c));
        }
        for (int c : nearStarts) {
            assertTrue(map.x(c) <= 11 && map.y(c) >= 3 && map.y(c) <= 7, "near defenders start by the door: " + map.format(c));
        }

        // a target made from the far candidate's own means on the fitting seeds (the first run's coarse+fine)
        TargetTable dummy = TargetTable.parse("dummy.csv", "map,placement,ratio,RND,GRD\nrooms,separated,1:1,0,0\n");
        Calibration.Result first = calibrate(s, List.of(near, far, plain), dummy, dir.resolve("first"));
        List<org.areaprotection.experiment.ResultsCsv.Row> rows = new java.util.ArrayList<>(
                org.areaprotection.experiment.ResultsCsv.read(dir.resolve("first/coarse/runs.csv")));
        rows.addAll(org.areaprotection.experiment.ResultsCsv.read(dir.resolve("first/fine/runs.csv")));
        Map<String, double[]> m = Calibration.means(rows);
        double rnd = m.get("far|separated|1:1|random")[0] / m.get("far|separated|1:1|random")[1];
        double grd = m.get("far|separated|1:1|greedy")[0] / m.get("far|separated|1:1|greedy")[1];
        TargetTable truth = TargetTable.parse("far.csv", String.format(Locale.ROOT,
                "map,placement,ratio,RND,GRD\nrooms,separated,1:1,%.6f,%.6f%n", rnd, grd));
        Calibration.Result r = calibrate(s, List.of(near, far, plain), truth, dir.resolve("second"));
        assertEquals("far", r.chosen().label());
        double nearGap = r.ranking().stream().filter(k -> k.candidate().label().equals("near")).findFirst().orElseThrow().fineGap();
        assertTrue(nearGap > 0, "the near rectangle fits as well as the far one: " + nearGap);
        assertTrue(first.ranking().size() == 4, "current, near, far, plain");
    }
}
