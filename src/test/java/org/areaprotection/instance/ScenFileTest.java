package org.areaprotection.instance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.RepoFiles;

class ScenFileTest {
    // 5 columns (width) x 3 rows (height); (1,1) is an obstacle
    private final GridMap map = GridMap.fromRows("m.map", ".....", ".@...", ".....");

    @TempDir
    Path dir;

    private static ScenFile scen(String text) {
        return ScenFile.parse("s.scen", List.of(text.split("\n")));
    }

    @Test
    void tabAndSpaceFormsReadTheSameXIsColumnYIsRow() {
        ScenFile tabs = scen("version 1\n0\tm.map\t5\t3\t4\t0\t0\t2\t4.82842712\n1\tm.map\t5\t3\t2\t1\t3\t2\t2\n");
        ScenFile spaces = scen("version 1.0\n0 maps/x/m.map 5 3 4 0 0 2 4.83\n\n1 maps/x/m.map 5 3 2 1 3 2 2.00\n");
        assertEquals("1", tabs.version());
        assertEquals("1.0", spaces.version());
        assertEquals(new ScenFile.Entry(2, 0, "m.map", 5, 3, 4, 0, 0, 2), tabs.entries().get(0));
        assertEquals(new ScenFile.Entry(4, 1, "maps/x/m.map", 5, 3, 2, 1, 3, 2), spaces.entries().get(1));
        for (ScenFile s : List.of(tabs, spaces)) {
            Instance inst = s.instance(map, 2, 10);
            // (4,0) is column 4 of row 0 = cell 4; (0,2) is row 2 = cell 10; on this 5 x 3 map a swap would be off the map
            assertArrayEquals(new int[] {4, 7}, inst.attackerStarts());
            assertArrayEquals(new int[] {10, 13}, inst.attackerTargets());
            assertEquals(10, inst.steps());
        }
        InstanceBuilder b = new InstanceBuilder(map);
        spaces.addDefenders(b, 0, 2);
        assertArrayEquals(new int[] {4, 7}, b.build().defenderStarts());
    }

    @Test
    void badLinesAndBadUseNameFileLineColumn() {
        String v = "version 1\n";
        assertBad("s.scen:2:9: map size 3 x 5 (width x height), but map m.map is 5 x 3", v + "0\tm.map\t3\t5\t0\t0\t4\t2\t5\n", 1);
        assertBad("s.scen:3: 3 attackers need scenario lines 1..3, but the file has 2",
                v + "0\tm.map\t5\t3\t0\t0\t4\t2\t5\n0\tm.map\t5\t3\t1\t0\t3\t2\t5\n", 3);
        assertBad("s.scen:2:13: attacker 0's start (1,1) is an obstacle", v + "0\tm.map\t5\t3\t1\t1\t4\t2\t5\n", 1);
        assertBad("s.scen:2:13: attacker 0's start (7,0) is off the 5 x 3 map (x in 0..4, y in 0..2)",
                v + "0\tm.map\t5\t3\t7\t0\t4\t2\t5\n", 1);
        assertBad("s.scen:3:17: attacker 1's target (4,2) is also the target of attacker 0 (line 2) (targets must be distinct)",
                v + "0\tm.map\t5\t3\t0\t0\t4\t2\t5\n0\tm.map\t5\t3\t1\t0\t4\t2\t5\n", 2);
        assertBad("s.scen:3:13: attacker 1's start (0,0) is also the start of attacker 0 (line 2)",
                v + "0\tm.map\t5\t3\t0\t0\t4\t2\t5\n0\tm.map\t5\t3\t0\t0\t3\t2\t5\n", 2);
        assertBad("s.scen:3:17: attacker 1's target (0,0) lies on the start of attacker 0 (line 2)",
                v + "0\tm.map\t5\t3\t0\t0\t4\t2\t5\n0\tm.map\t5\t3\t1\t0\t0\t0\t5\n", 2);
        assertBad("s.scen:2:15: start y 'y' is not an integer", v + "0\tm.map\t5\t3\t0\ty\t4\t2\t5\n", 1);
        assertBad("s.scen:2: 5 columns, expected 9: bucket, map, width, height, start x, start y, goal x, goal y, optimal length",
                v + "0 m.map 5 3 0\n", 1);
        assertBad("s.scen:1:1: expected 'version 1' or 'version 1.0', found '0 m.map 5 3 0 0 4 2 5'", "0 m.map 5 3 0 0 4 2 5\n", 1);
        assertBad("s.scen:1:9: unknown scenario version '2' (known: 1, 1.0)", "version 2\n", 0);
    }

    private void assertBad(String expected, String text, int attackers) {
        InputException e = assertThrows(InputException.class, () -> scen(text).instance(map, attackers, 5));
        assertEquals(expected, e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
    }

    @Test
    void mapFileIsFoundBesideTheScenarioEvenWhenTheColumnNamesAnotherFolder() throws IOException {
        Files.writeString(dir.resolve("m.map"), "type octile\nheight 3\nwidth 5\nmap\n.....\n.@...\n.....\n");
        Path s = dir.resolve("m.scen");
        Files.writeString(s, "version 1.0\n0 maps/wc3maps/m.map 5 3 4 0 0 2 4.83\n");
        ScenFile scen = ScenFile.read(s);
        assertEquals(dir.resolve("m.map"), scen.mapFile());
        Files.writeString(s, "version 1.0\n0 maps/wc3maps/gone.map 5 3 4 0 0 2 4.83\n");
        InputException e = assertThrows(InputException.class, () -> ScenFile.read(s).mapFile());
        assertEquals(s + ":2:3: map 'maps/wc3maps/gone.map' not found beside the scenario file nor in the working directory;"
                + " give --map", e.getMessage());
    }

    @Test
    void movingAiScenarioRunsAndItsPlanValidates() {
        Path scenPath = RepoFiles.movingAi("den312d-random-1.scen");
        ScenFile scen = ScenFile.read(scenPath);
        assertEquals("1", scen.version());
        GridMap map = GridMap.load(scen.mapFile());
        assertEquals("den312d.map", map.name());
        InstanceBuilder b = new InstanceBuilder(map).steps(150);
        scen.addAttackers(b, 0, 100);
        scen.addDefenders(b, 100, 100); // the next hundred lines' starts
        Instance inst = b.build();
        ScenFile.Entry first = scen.entries().get(0);
        assertEquals(map.cell(first.startX(), first.startY()), inst.attackerStart(0));
        assertEquals(map.cell(first.goalX(), first.goalY()), inst.attackerTarget(0));
        RunResult r = new Simulation(inst, Strategies.create(Strategies.defaultName(), Params.empty()), 3).recording(true).run();
        assertEquals(List.of(), RunValidator.check(inst, r.trajectory()));
        assertTrue(r.arrived() >= 0 && r.arrived() <= 100);
    }

    @Test
    void version10SpaceSeparatedDarkForestScenarioRuns() {
        ScenFile scen = ScenFile.read(RepoFiles.movingAi("darkforest.map.scen"));
        assertEquals("1.0", scen.version());
        assertEquals("maps/wc3maps/darkforest.map", scen.entries().get(0).map());
        Path mapFile = scen.mapFile();
        assertEquals("darkforest.map", mapFile.getFileName().toString());
        Instance inst = scen.instance(GridMap.load(mapFile), 20, 30);
        assertEquals(inst.map().cell(103, 401), inst.attackerStart(0)); // first line: 56 ... 512 512 103 401 206 217
        assertEquals(inst.map().cell(206, 217), inst.attackerTarget(0));
        RunResult r = new Simulation(inst, Strategies.create(Strategies.defaultName(), Params.empty()), 1).recording(true).run();
        assertEquals(List.of(), RunValidator.check(inst, r.trajectory()));
    }
}
