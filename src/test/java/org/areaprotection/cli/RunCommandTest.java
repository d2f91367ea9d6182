package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.sim.IndependentPlanChecker;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;
import org.areaprotection.testing.RepoFiles;
import org.areaprotection.testing.Slow;

class RunCommandTest {
    private static Path write(Path dir, String name, String text) throws Exception {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    static final String ROOMS = "type octile\nheight 5\nwidth 11\nmap\n"
            + "@@@@@@@@@@@\n@.........@\n@....@....@\n@....@....@\n@@@@@@@@@@@\n";

    @Test
    void printsTheResultLineLastAndWritesIdenticalPlansTwice(@TempDir Path dir) throws Exception {
        Path map = write(dir, "rooms.map", ROOMS);
        String[] args = {"run", "--map", map.toString(), "--attackers", "4", "--defenders", "3",
                "--attacker-area", "1,1,4,3", "--target-area", "6,1,9,3", "--steps", "25", "--seed", "9",
                "--plan-out", dir.resolve("a.plan").toString()};
        Outcome first = Cli.run(args);
        assertEquals(0, first.code(), first.err());
        assertTrue(first.lastLine().matches("result arrived=\\d attackers=4 defenders=3 steps=25"), first.lastLine());
        args[args.length - 1] = dir.resolve("b.plan").toString();
        Outcome second = Cli.run(args);
        assertEquals(first.out(), second.out());
        byte[] a = Files.readAllBytes(dir.resolve("a.plan"));
        byte[] b = Files.readAllBytes(dir.resolve("b.plan"));
        assertEquals(new String(a, StandardCharsets.UTF_8), new String(b, StandardCharsets.UTF_8));
        String[] rows = ROOMS.split("\n");
        String plan = Files.readString(dir.resolve("a.plan"));
        assertEquals(List.of(), IndependentPlanChecker.check(plan, java.util.Arrays.copyOfRange(rows, 4, rows.length)));
        assertEquals(first.lastLine(), "result arrived=" + IndependentPlanChecker.arrivedInLastLine(plan) + " attackers=4 defenders=3 steps=25");
    }

    @Test
    @Slow
    void darkForestPaperSizeRunWritesAValidPlan(@TempDir Path dir) throws Exception {
        Path df = RepoFiles.movingAi("darkforest.map");
        Path plan = dir.resolve("df.plan");
        Outcome o = Cli.run("run", "--map", df.toString(), "--attackers", "100", "--defenders", "100", "--plan-out", plan.toString());
        assertEquals(0, o.code(), o.err());
        String text = Files.readString(plan);
        String[] mapLines = Files.readString(df).split("\n");
        List<String> problems = IndependentPlanChecker.check(text, java.util.Arrays.copyOfRange(mapLines, 4, mapLines.length));
        assertEquals(List.of(), problems);
        assertEquals("result arrived=" + IndependentPlanChecker.arrivedInLastLine(text) + " attackers=100 defenders=100 steps=150", o.lastLine());
    }

    @Test
    @Slow
    void withFewDefendersLraStarBringsAttackersHome() {
        Path df = RepoFiles.movingAi("darkforest.map");
        // attackers about 210 cells (mean shortest path) from their targets, 10 defenders, 400 steps
        Outcome o = Cli.run("run", "--map", df.toString(), "--attackers", "100", "--defenders", "10",
                "--attacker-area", "70,80,89,99", "--target-area", "120,240,139,259", "--steps", "400", "--seed", "1");
        assertEquals(0, o.code(), o.err());
        int arrived = Integer.parseInt(o.lastLine().replaceAll("result arrived=(\\d+) .*", "$1"));
        assertTrue(arrived >= 80, o.lastLine());
    }

    private static void assertBadInput(Outcome o, String expectedFragment) {
        assertEquals(2, o.code(), o.out() + o.err());
        String err = o.err().strip();
        assertFalse(err.contains("\n"), "one line only: " + err);
        assertFalse(err.contains("Exception"), "no stack trace: " + err);
        assertTrue(err.contains(expectedFragment), err);
    }

    @Test
    void badInputIsOneLineAndExitCodeTwo(@TempDir Path dir) throws Exception {
        assertBadInput(Cli.run("run", "--map", write(dir, "empty.map", "").toString()), "empty.map: empty map file");
        assertBadInput(Cli.run("run", "--map", write(dir, "nohead.map", "height 2\nwidth 2\nmap\n..\n..\n").toString()),
                "nohead.map:1:1: expected header line 'type ...'");
        assertBadInput(Cli.run("run", "--map", write(dir, "neg.map", "type octile\nheight -1\nwidth 2\nmap\n").toString()),
                "neg.map:2:8: height must be positive");
        assertBadInput(Cli.run("run", "--map", write(dir, "few.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n").toString()),
                "few.map:7: too few rows");
        assertBadInput(Cli.run("run", "--map", write(dir, "ragged.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.\n").toString()),
                "ragged.map:6:2: row has 1 characters");
        assertBadInput(Cli.run("run", "--map", write(dir, "char.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.?\n").toString()),
                "char.map:6:2: unknown map character '?'");
        assertBadInput(Cli.run("run", "--map", dir.resolve("missing.map").toString()), "missing.map: no such file");
        Path rooms = write(dir, "rooms.map", ROOMS);
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--attacker-area", "0,0,20,3"), "--attacker-area 0,0,20,3 is off the map");
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--attackers", "30", "--attacker-area", "1,1,4,3"),
                "attacker area 1,1,4,3 has 12 free cells, too few for 30 attackers");
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--strategy", "nope"), "unknown strategy 'nope'");
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--frobnicate"), "unknown flag --frobnicate");
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--param", "nope.x=1"), "unknown parameter nope.x");
        assertBadInput(Cli.run("run", "--map", rooms.toString(), "--steps", "many"), "--steps 'many': not an integer");
        assertBadInput(Cli.run("frobnicate"), "unknown command 'frobnicate'");
    }

    @Test
    void everyCommandHasHelp() {
        Outcome top = Cli.run("--help");
        assertEquals(0, top.code());
        for (String name : Main.commands().keySet()) {
            assertTrue(top.out().contains(name), name);
            Outcome h = Cli.run(name, "--help");
            assertEquals(0, h.code(), name);
            assertTrue(h.out().startsWith("usage: " + name) || h.out().contains("usage:"), name + ": " + h.out());
        }
    }
}
