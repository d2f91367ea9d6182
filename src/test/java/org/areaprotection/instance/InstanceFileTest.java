package org.areaprotection.instance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class InstanceFileTest {
    static final String MAP_TEXT = """
            type octile
            height 6
            width 10
            map
            ..........
            ..@@@@....
            ..........
            ....@.....
            ....@.....
            ..........
            """;

    // 5 columns x 3 rows; (1,1) is an obstacle
    private final GridMap small = GridMap.fromRows("t", ".....", ".@...", ".....");

    @TempDir
    Path dir;

    private Path mapFile() throws IOException {
        Path p = dir.resolve("rooms.map");
        Files.writeString(p, MAP_TEXT);
        return p;
    }

    private static Instance drawn(GridMap map, long seed) {
        Rect whole = new Rect(0, 0, map.width() - 1, map.height() - 1);
        return InstanceGenerator.generate(map, new Placement(new Rect(0, 0, 3, 5), new Rect(6, 0, 9, 5), whole), 6, 4, 25, seed);
    }

    private static String plan(Instance inst, long seed) {
        return PlanFile.format(new Simulation(inst, Strategies.create(Strategies.defaultName(), Params.empty()), seed)
                .recording(true).run());
    }

    @Test
    void saveThenLoadGivesTheSameInstanceAndAByteIdenticalPlan() throws IOException {
        Path mapPath = mapFile();
        GridMap map = GridMap.load(mapPath);
        Instance original = drawn(map, 11);
        Path file = dir.resolve("runs").resolve("one.instance");
        InstanceFile.save(original, mapPath, file);
        String text = Files.readString(file);
        assertTrue(text.contains("\nmap_file=../rooms.map\n"), text);

        InstanceFile.Loaded loaded = InstanceFile.read(file, null);
        Instance back = loaded.instance();
        assertEquals(mapPath.toAbsolutePath().normalize(), loaded.mapFile().toAbsolutePath().normalize());
        assertEquals("rooms.map", back.map().name());
        assertArrayEquals(original.attackerStarts(), back.attackerStarts());
        assertArrayEquals(original.attackerTargets(), back.attackerTargets());
        assertArrayEquals(original.defenderStarts(), back.defenderStarts());
        assertEquals(original.steps(), back.steps());
        assertEquals(text, InstanceFile.format(back, "../rooms.map"));

        for (long seed : new long[] {1, 5}) {
            assertEquals(plan(original, seed), plan(back, seed), "seed " + seed);
        }
        // the comparison can fail: another instance gives another plan
        assertNotEquals(plan(original, 1), plan(drawn(map, 12), 1));
    }

    @Test
    void formatIsTheDocumentedText() {
        Instance inst = new InstanceBuilder(small).steps(7).attacker(0, 0, 4, 2).attacker(3, 1, 0, 2).defender(2, 0).build();
        assertEquals("""
                area-protection-instance 1
                # attacker (start) (target), defender (start); x = column, y = row, (0,0) top-left
                map_file=t.map
                width=5
                height=3
                steps=7
                attackers=2
                defenders=1
                attacker (0,0) (4,2)
                attacker (3,1) (0,2)
                defender (2,0)
                """, InstanceFile.format(inst, "t.map"));
    }

    @Test
    void readsCommentsBlankLinesAnyKeyOrderAndInterleavedTeams() {
        Instance inst = parse("""
                # hand-written
                area-protection-instance 1

                steps=3
                defenders=2
                attackers=1
                height=3
                width=5
                map_file=whatever.map
                defender (2,0)
                # the only attacker
                attacker   ( 0 , 0 )(4,2)
                defender (3,2)
                """);
        assertArrayEquals(new int[] {0}, inst.attackerStarts());
        assertArrayEquals(new int[] {14}, inst.attackerTargets());
        assertArrayEquals(new int[] {2, 13}, inst.defenderStarts());
        assertEquals(3, inst.steps());
    }

    @Test
    void mapFileResolvesBesideTheInstanceThenFromTheWorkingDirectoryAndMapOverrides() throws IOException {
        Path mapPath = mapFile();
        GridMap map = GridMap.load(mapPath);
        Instance inst = drawn(map, 3);
        // relative to the working directory only: the instance lies elsewhere
        String fromCwd = Path.of("").toAbsolutePath().relativize(mapPath.toAbsolutePath()).toString();
        Path elsewhere = Files.createDirectories(dir.resolve("a").resolve("b")).resolve("x.instance");
        Files.writeString(elsewhere, InstanceFile.format(inst, fromCwd));
        assertArrayEquals(inst.starts(), InstanceFile.load(elsewhere).starts());

        Files.writeString(elsewhere, InstanceFile.format(inst, "nowhere/rooms.map"));
        InputException e = assertThrows(InputException.class, () -> InstanceFile.load(elsewhere));
        assertEquals(elsewhere + ":3:10: map file 'nowhere/rooms.map' not found beside the instance file nor in the working"
                + " directory (give --map to name it)", e.getMessage());
        InstanceFile.Loaded over = InstanceFile.read(elsewhere, map);
        assertArrayEquals(inst.starts(), over.instance().starts());
        assertEquals(null, over.mapFile());

        GridMap wrongSize = GridMap.fromRows("w.map", "....", "....");
        assertEquals(elsewhere + ":4: width=10, height=6, but map w.map is 4 x 2",
                assertThrows(InputException.class, () -> InstanceFile.read(elsewhere, wrongSize)).getMessage());
    }

    @Test
    void malformedFilesNameFileLineAndColumnOnOneLine() {
        String head = "area-protection-instance 1\nmap_file=t.map\nwidth=5\nheight=3\nsteps=4\n";
        // bad counts
        assertBad("f:9: the file ends after 1 attacker line, but attackers=2 (line 6)",
                head + "attackers=2\ndefenders=1\nattacker (0,0) (4,2)\n");
        assertBad("f:10: more defender lines than defenders=1 (line 7)",
                head + "attackers=1\ndefenders=1\nattacker (0,0) (4,2)\ndefender (2,0)\ndefender (3,0)\n");
        // a cell off the map, on an obstacle
        assertBad("f:8:10: attacker 0's start (5,0) is off the 5 x 3 map (x in 0..4, y in 0..2)",
                head + "attackers=1\ndefenders=0\nattacker (5,0) (4,2)\n");
        assertBad("f:9:10: defender 0's start (1,1) is an obstacle",
                head + "attackers=1\ndefenders=1\nattacker (0,0) (4,2)\ndefender (1,1)\n");
        // two agents on a cell, duplicate targets, a start on a target
        assertBad("f:9:10: defender 0's start (0,0) is also the start of attacker 0 (line 8)",
                head + "attackers=1\ndefenders=1\nattacker (0,0) (4,2)\ndefender (0,0)\n");
        assertBad("f:9:16: attacker 1's target (4,2) is also the target of attacker 0 (line 8) (targets must be distinct)",
                head + "attackers=2\ndefenders=0\nattacker (0,0) (4,2)\nattacker (1,0) (4,2)\n");
        assertBad("f:9:10: defender 0's start (4,2) lies on the target of attacker 0 (line 8)",
                head + "attackers=1\ndefenders=1\nattacker (0,0) (4,2)\ndefender (4,2)\n");
        // syntax
        assertBad("f:1:1: expected 'area-protection-instance 1' (or a 2017-prototype file with an 'Agents:' block), found 'hello'",
                "hello\n");
        assertBad("f:1:26: unsupported version '2' (this program reads version 1)", "area-protection-instance 2\n");
        assertBad("f:7: missing 'defenders=' before the agent lines", head + "attackers=0\n");
        assertBad("f:6:1: unknown key 'colour' (keys: map_file, width, height, steps, attackers, defenders;"
                + " agent lines: attacker (x,y) (x,y), defender (x,y))", head + "colour=red\n");
        assertBad("f:6:1: steps given twice (first on line 5)", head + "steps=5\n");
        assertBad("f:5: steps 'many' is not an integer", head.replace("steps=4", "steps=many") + "attackers=0\ndefenders=0\n");
        assertBad("f:8:10: bad cell '(0;0)': expected (x,y), two integers",
                head + "attackers=1\ndefenders=0\nattacker (0;0) (4,2)\n");
        assertBad("f:8:15: expected a cell (x,y)", head + "attackers=1\ndefenders=0\nattacker (0,0)\n");
        assertBad("f:8:22: unexpected 'x' after the agent's cells", head + "attackers=1\ndefenders=0\nattacker (0,0) (4,2) x\n");
        assertBad("f:9:1: expected an agent line 'attacker (x,y) (x,y)' or 'defender (x,y)', found 'steps=3' (the header keys come first)",
                head + "attackers=1\ndefenders=0\nattacker (0,0) (4,2)\nsteps=3\n");
        assertBad("f:3: width=6, height=3, but map t is 5 x 3", head.replace("width=5", "width=6") + "attackers=0\ndefenders=0\n");
    }

    private Instance parse(String text) {
        return InstanceFile.parse("f", List.of(text.split("\n", -1)), small);
    }

    private void assertBad(String expected, String text) {
        InputException e = assertThrows(InputException.class, () -> parse(text));
        assertEquals(expected, e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
    }

    @Test
    void loadRecognisesThePrototypeForm() throws IOException {
        Path p = dir.resolve("proto.map");
        Files.writeString(p, ".....\n.@...\n.....\nAgents:\n2\n0,0,4,2,0\n1,2,3\n", StandardCharsets.UTF_8);
        InstanceFile.Loaded l = InstanceFile.read(p, null);
        assertArrayEquals(new int[] {4}, l.instance().attackerStarts());
        assertArrayEquals(new int[] {10}, l.instance().attackerTargets());
        assertArrayEquals(new int[] {13}, l.instance().defenderStarts());
        assertEquals(p, l.mapFile());
        // and an instance file may name the prototype file as its map: its grid is used
        Path inst = dir.resolve("again.instance");
        InstanceFile.save(l.instance(), p, inst);
        assertTrue(Files.readString(inst).contains("map_file=proto.map\n"));
        Instance back = InstanceFile.load(inst);
        assertArrayEquals(l.instance().starts(), back.starts());
        assertEquals("proto.map", back.map().name());
    }
}
