package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SemanticsFlagTest {
    private static final String INSTANCE = "scenarios/crosscheck/instances/empty-32-32-overlap-10-s1.txt";

    private static void oneLineExitTwo(Cli.Outcome o, String expected) {
        assertEquals(2, o.code(), o.out());
        assertEquals(1, o.err().strip().lines().count(), o.err());
        assertTrue(o.err().contains(expected), o.err());
    }

    @Test
    void runUnderThePrototypesSemanticsGivesThePrototypesCount() {
        // the prototype's own GRD on this instance: 14 arrivals after 150 rounds (scenarios/crosscheck)
        Cli.Outcome o = Cli.run("run", "--instance", INSTANCE, "--strategy", "greedy", "--semantics", "prototype");
        assertEquals(0, o.code(), o.err());
        assertTrue(o.out().contains("semantics prototype"), o.out());
        assertEquals("result arrived=14 attackers=20 defenders=10 steps=150", o.lastLine());
        Cli.Outcome standard = Cli.run("run", "--instance", INSTANCE, "--strategy", "greedy");
        Cli.Outcome explicit = Cli.run("run", "--instance", INSTANCE, "--strategy", "greedy", "--semantics", "standard");
        assertEquals(standard.out(), explicit.out());
        assertTrue(!standard.out().contains("semantics"), standard.out());
    }

    @Test
    void unknownValuesAndSettingsThePrototypeHasNotAreOneLineAndExitTwo() {
        oneLineExitTwo(Cli.run("run", "--instance", INSTANCE, "--semantics", "paper"), "unknown semantics 'paper'");
        oneLineExitTwo(Cli.run("run", "--instance", INSTANCE, "--semantics", "prototype", "--param", "move.repairAfter=2"),
                "move.repairAfter cannot be honoured under --semantics prototype");
        oneLineExitTwo(Cli.run("run", "--instance", INSTANCE, "--semantics", "prototype", "--strategy", "bottleneck",
                "--param", "bottleneck.radius=8"), "bottleneck.radius cannot be honoured");
        oneLineExitTwo(Cli.run("tune", "scenarios/paper.scenario", "--out", "/nonexistent/x", "--semantics", "prototype"),
                "cannot be honoured under --semantics prototype");
        oneLineExitTwo(Cli.run("paper", "--semantics", "xyz"), "unknown semantics 'xyz'");
    }

    private static String scenario(String semanticsLine) {
        return """
                name = tiny
                attackers = 4
                steps = 30
                seeds = 1..2
                ratios = 1:1
                strategies = random greedy
                placements = overlap
                maps = rooms
                %s
                map.rooms.file = rooms.map
                map.rooms.overlap.attackers = 1,1,3,3
                map.rooms.overlap.defenders = 1,1,3,3
                map.rooms.overlap.targets = 6,1,9,3
                """.formatted(semanticsLine);
    }

    @Test
    void scenarioFilesChooseTheSemanticsAndTheFlagOverridesIt(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("rooms.map"), "type octile\nheight 5\nwidth 11\nmap\n"
                + "@@@@@@@@@@@\n@.........@\n@....@....@\n@....@....@\n@@@@@@@@@@@\n");
        Path proto = dir.resolve("proto.scenario");
        Files.writeString(proto, scenario("semantics = prototype"));
        Path std = dir.resolve("std.scenario");
        Files.writeString(std, scenario(""));
        assertEquals(0, Cli.run("experiment", proto.toString(), "--out", dir.resolve("a").toString()).code());
        assertEquals(0, Cli.run("experiment", std.toString(), "--out", dir.resolve("b").toString(),
                "--semantics", "prototype").code());
        assertEquals(0, Cli.run("experiment", std.toString(), "--out", dir.resolve("c").toString()).code());
        List<String> a = columns(dir.resolve("a/runs.csv"));
        assertEquals(a, columns(dir.resolve("b/runs.csv")));
        assertEquals(4, a.size());
        Cli.Outcome run = Cli.run("run", "--scenario", proto.toString());
        assertTrue(run.out().contains("semantics prototype"), run.out());

        Path bad = dir.resolve("bad.scenario");
        Files.writeString(bad, scenario("semantics = fast"));
        Cli.Outcome o = Cli.run("experiment", bad.toString(), "--out", dir.resolve("d").toString());
        oneLineExitTwo(o, "bad.scenario:9");
        assertTrue(o.err().contains("unknown semantics 'fast'"), o.err());
    }

    /** Rows (results only: timings are kept in another file). */
    private static List<String> columns(Path csv) {
        return ResultsCsv.read(csv).stream().map(ResultsCsv.Row::text).toList();
    }
}
