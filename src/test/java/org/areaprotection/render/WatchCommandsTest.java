package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/** {@code run --gif/--png/--ascii} and {@code replay} through the command line, as a user calls them. */
class WatchCommandsTest {
    @TempDir
    Path dir;
    Path map;

    @BeforeEach
    void writeMap() throws IOException {
        map = dir.resolve("rooms.map");
        Files.writeString(map, Fixtures.mapFileText());
    }

    private String[] run(String... extra) {
        List<String> a = new ArrayList<>(List.of("run", "--map", map.toString(), "--attackers", "5", "--defenders", "3",
                "--attacker-area", "0,0,9,5", "--target-area", "0,7,19,9", "--steps", "25", "--seed", "3"));
        a.addAll(Arrays.asList(extra));
        return a.toArray(new String[0]);
    }

    @Test
    void replayOutlinesTheStrategysGroupsFromTheFileBesideThePlan() throws IOException {
        Path plan = dir.resolve("cut.plan");
        Path g1 = dir.resolve("cut-run.gif");
        Path g2 = dir.resolve("cut-replay.gif");
        Outcome r = Cli.run(run("--strategy", "min-cut", "--plan-out", plan.toString(), "--gif", g1.toString()));
        assertEquals(0, r.code(), r.err());
        Path groups = org.areaprotection.sim.PlanFile.groupsFile(plan);
        assertTrue(Files.exists(groups), "min-cut reports its cut cells, written beside the plan");
        assertTrue(Files.readString(groups).startsWith("group=("), Files.readString(groups));
        Outcome p = Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--gif", g2.toString());
        assertEquals(0, p.code(), p.err());
        assertEquals(-1L, Files.mismatch(g1, g2), "replay draws the cut cells as run did");
        // without the groups file the picture lacks the outlines
        Files.delete(groups);
        Path g3 = dir.resolve("cut-replay-bare.gif");
        assertEquals(0, Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--gif", g3.toString()).code());
        assertTrue(Files.mismatch(g1, g3) >= 0, "no groups file: no outlines");
        // a strategy without groups leaves no stale groups file behind
        Files.writeString(groups, "group=(0,0),\n");
        assertEquals(0, Cli.run(run("--strategy", "greedy", "--plan-out", plan.toString())).code());
        assertTrue(!Files.exists(groups));
        // a malformed groups file is bad input naming its line
        assertEquals(0, Cli.run(run("--strategy", "min-cut", "--plan-out", plan.toString())).code());
        Files.writeString(groups, "group=(0,0)\ngroups=(1,1)\n");
        Outcome bad = Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--gif", g2.toString());
        assertEquals(2, bad.code());
        assertTrue(bad.err().strip().endsWith("cut.plan.groups:2:1: expected 'group=(x,y),...'"), bad.err());
    }

    @Test
    void replayOfAPlanWrittenByRunGivesTheSameGifBytes() throws IOException {
        for (String[] flags : List.of(new String[0], new String[] {"--gif-every", "4", "--cell-size", "3", "--gif-delay", "60"})) {
            Path plan = dir.resolve("run.plan");
            Path g1 = dir.resolve("run.gif");
            Path g2 = dir.resolve("replay.gif");
            List<String> runArgs = new ArrayList<>(List.of(run("--plan-out", plan.toString(), "--gif", g1.toString())));
            runArgs.addAll(List.of(flags));
            Outcome r = Cli.run(runArgs.toArray(new String[0]));
            assertEquals(0, r.code(), r.err());
            assertTrue(r.lastLine().startsWith("result arrived="), r.out());
            List<String> replayArgs = new ArrayList<>(List.of("replay", "--map", map.toString(), "--plan", plan.toString(), "--gif", g2.toString()));
            replayArgs.addAll(List.of(flags));
            Outcome p = Cli.run(replayArgs.toArray(new String[0]));
            assertEquals(0, p.code(), p.err());
            assertEquals("", p.err());
            assertTrue(Files.size(g1) > 1000);
            assertEquals(-1L, Files.mismatch(g1, g2), "replay GIF differs from run GIF with flags " + Arrays.toString(flags));
            // both report the same score
            assertEquals(r.lastLine().replace("result", ""), p.lastLine().replace("replay", ""));
        }
    }

    @Test
    void gifHasOneFramePerKeptStep() throws IOException {
        Path g = dir.resolve("a.gif");
        Outcome r = Cli.run(run("--gif", g.toString(), "--gif-every", "7"));
        assertEquals(0, r.code(), r.err());
        assertEquals(5, Fixtures.decode(Files.readAllBytes(g)).frames().size()); // steps 0, 7, 14, 21, 25
        assertTrue(r.out().contains("gif " + g + ": 5 frames"), r.out());
    }

    @Test
    void pngAndAsciiShowTheRequestedStep() throws IOException {
        Path png = dir.resolve("snap.png");
        Outcome r = Cli.run(run("--png", png.toString(), "--at", "0", "--ascii"));
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(20 * 12, img.getWidth()); // auto cell size 12 for a 20 x 10 map
        assertTrue(r.out().contains("step 0/25 arrived 0/5\n"), r.out());
        assertTrue(r.lastLine().startsWith("result arrived="), "result stays the last line: " + r.out());
        // the terminal view at the start has 5 attackers and 3 defenders
        String view = r.out().substring(r.out().indexOf("step 0/25"));
        long attackers = view.lines().skip(1).limit(10).flatMapToInt(String::chars).filter(c -> c == 'a').count();
        long defenders = view.lines().skip(1).limit(10).flatMapToInt(String::chars).filter(c -> c == 'd').count();
        assertEquals(5, attackers);
        assertEquals(3, defenders);

        Outcome end = Cli.run(run("--ascii"));
        assertTrue(end.out().contains("step 25/25 arrived "), end.out());
    }

    private Path validPlan() {
        Path plan = dir.resolve("valid.plan");
        Outcome r = Cli.run(run("--plan-out", plan.toString()));
        assertEquals(0, r.code(), r.err());
        return plan;
    }

    /** Replays a plan with one line replaced; returns the outcome. */
    private Outcome replayWith(Path valid, int lineNo, java.util.function.UnaryOperator<String> edit) throws IOException {
        List<String> lines = new ArrayList<>(Files.readAllLines(valid));
        lines.set(lineNo - 1, edit.apply(lines.get(lineNo - 1)));
        Path bad = dir.resolve("bad.plan");
        Files.write(bad, lines);
        return Cli.run("replay", "--map", map.toString(), "--plan", bad.toString(), "--gif", dir.resolve("bad.gif").toString());
    }

    private void assertRefused(Outcome o, int line, String what) {
        assertEquals(2, o.code(), what + ": " + o.err());
        assertEquals(1, o.errLines().size(), what + ": one line on stderr, got " + o.err());
        assertTrue(o.err().contains("bad.plan:" + line + ":"), what + ": names line " + line + ": " + o.err());
        assertFalse(Files.exists(dir.resolve("bad.gif")), what + ": no picture written");
    }

    @Test
    void plansThatBreakTheFormatOrTheRulesGetOneLineNamingTheLineAndExitCode2() throws IOException {
        Path valid = validPlan();
        // a bad pair in configuration 3 (line 12)
        assertRefused(replayWith(valid, 12, l -> l.replaceFirst("\\(([0-9]+),([0-9]+)\\)", "($1;$2)")), 12, "bad pair");
        // a pair missing: wrong agent count in configuration 6 (line 15)
        assertRefused(replayWith(valid, 15, l -> l.replaceFirst("\\([0-9]+,[0-9]+\\),$", "")), 15, "too few pairs");
        // one pair too many in the starts line (line 6)
        assertRefused(replayWith(valid, 6, l -> l + ",(0,9)"), 6, "too many starts");
        // lines out of order: configuration 5 numbered 6 (line 14)
        assertRefused(replayWith(valid, 14, l -> l.replaceFirst("^5:", "6:")), 14, "out of order");
        // a configuration line missing: configuration 5 (line 14) gone, so line 14 holds configuration 6
        List<String> lines = new ArrayList<>(Files.readAllLines(valid));
        lines.remove(13);
        Path bad = dir.resolve("bad.plan");
        Files.write(bad, lines);
        assertRefused(Cli.run("replay", "--map", map.toString(), "--plan", bad.toString(), "--gif", dir.resolve("bad.gif").toString()),
                14, "missing line");
        // agents= disagreeing with attackers + defenders (line 2)
        assertRefused(replayWith(valid, 2, l -> "agents=9"), 2, "agent count");
        // a well-formed line with an impossible move: configuration 9 (line 18) teleports attacker 0
        assertRefused(replayWith(valid, 18, l -> l.replaceFirst("^9:\\([0-9]+,[0-9]+\\)", "9:(19,0)")), 18, "jump");
        // a pair off the map (line 20)
        assertRefused(replayWith(valid, 20, l -> l.replaceFirst("\\([0-9]+,[0-9]+\\)", "(20,0)")), 20, "off the map");
    }

    @Test
    void badWatchingFlagsAreOneLineAndExitCode2() {
        String gif = dir.resolve("x.gif").toString();
        for (String[] args : List.of(
                run("--png", dir.resolve("x.png").toString(), "--at", "26"),
                run("--gif", gif, "--gif-every", "0"),
                run("--gif-every", "2"),
                run("--at", "3"),
                run("--cell-size", "4"),
                run("--gif", gif, "--cell-size", "999"),
                run("--gif", gif, "--gif-delay", "5"),
                new String[] {"replay", "--map", map.toString(), "--plan", dir.resolve("nope.plan").toString(), "--gif", gif},
                new String[] {"replay", "--map", map.toString(), "--plan", dir.resolve("nope.plan").toString()})) {
            Outcome o = Cli.run(args);
            assertEquals(2, o.code(), Arrays.toString(args) + ": " + o.err());
            assertEquals(1, o.errLines().size(), Arrays.toString(args) + ": " + o.err());
            assertFalse(Files.exists(Path.of(gif)));
        }
    }

    @Test
    void asciiRefusesWideMaps() throws IOException {
        Path wide = dir.resolve("wide.map");
        String row = ".".repeat(AsciiView.MAX_WIDTH + 1);
        Files.writeString(wide, "type octile\nheight 2\nwidth " + row.length() + "\nmap\n" + row + "\n" + row + "\n");
        Outcome o = Cli.run("run", "--map", wide.toString(), "--attackers", "1", "--defenders", "1", "--steps", "2", "--ascii");
        assertEquals(2, o.code(), o.err());
        assertTrue(o.err().contains("--ascii"), o.err());
    }
}
