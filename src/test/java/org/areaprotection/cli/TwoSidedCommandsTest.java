package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code run --attacker-strategy}, two-sided experiments with their trailing column, and {@code report}. */
class TwoSidedCommandsTest {

    private static Path scenario(Path dir, String extra) throws Exception {
        return TinyScenario.write(dir, TinyScenario.text("1..2", "1:1 1:2", "random greedy") + extra);
    }

    @Test
    void badAttackerInputIsOneLineAndExitCodeTwo(@TempDir Path dir) throws Exception {
        Path s = scenario(dir, "");
        Cli.Outcome o = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:1", "--attacker-strategy", "sneaky");
        assertEquals(2, o.code());
        assertEquals("area-protection run: unknown attacker strategy 'sneaky' (known: fixed, reassign, detour)", o.err().strip());
        o = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:1", "--attacker-strategy", "reassign", "--param",
                "reassign.evry=3");
        assertEquals(2, o.code());
        assertEquals(1, o.err().strip().lines().count(), o.err());
        assertTrue(o.err().contains("unknown parameter reassign.evry for reassign (known: reassign.blockedAfter, reassign.blockedCount, reassign.every, reassign.minGap, reassign.restart)"), o.err());
        o = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:1", "--param", "detour.every=0");
        assertEquals(2, o.code());
        assertTrue(o.err().contains("parameter detour.every=0: must be in 1..1000000"), o.err());
        o = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:1", "--semantics", "prototype", "--attacker-strategy", "detour");
        assertEquals(2, o.code());
        assertEquals("area-protection run: --semantics prototype plays the paper's fixed attackers only; attacker strategy detour is refused",
                o.err().strip());
        assertEquals(0, Cli.run("run", "--scenario", s.toString(), "--ratio", "1:1", "--semantics", "prototype",
                "--attacker-strategy", "fixed").code());
        Path bad = scenario(dir, "attacker-strategies = fixed sneaky\n");
        o = Cli.run("experiment", bad.toString(), "--out", dir.resolve("out").toString());
        assertEquals(2, o.code());
        assertTrue(o.err().contains("tiny.scenario:13:"), o.err());
        assertTrue(o.err().contains("unknown attacker strategy 'sneaky'"), o.err());
        assertFalse(Files.exists(dir.resolve("out").resolve("runs.csv")));
    }

    @Test
    void runNamesTheAttackersAndExplainsTheirPlanning(@TempDir Path dir) throws Exception {
        Path s = scenario(dir, "");
        Cli.Outcome plain = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:2");
        Cli.Outcome fixed = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:2", "--attacker-strategy", "fixed");
        assertEquals(plain.out(), fixed.out(), "fixed is the default, output and all");
        Cli.Outcome re = Cli.run("run", "--scenario", s.toString(), "--ratio", "1:2", "--attacker-strategy", "reassign",
                "--explain");
        assertEquals(0, re.code(), re.err());
        assertTrue(re.out().contains(", attacker strategy reassign"), re.out());
        assertTrue(re.out().contains("attackers:\n  reassign: at step 1, 50 steps after the last re-matching and once 5 attackers have become blocked (3 still phases) since the last, 30 steps after it at the soonest"), re.out());
    }

    @Test
    void twoSidedExperimentsCrossTheStrategiesResumeAndReport(@TempDir Path dir) throws Exception {
        Path s = scenario(dir, "attacker-strategies = fixed reassign detour\n");
        Path out = dir.resolve("out");
        Cli.Outcome o = Cli.run("experiment", s.toString(), "--out", out.toString(), "--threads", "2");
        assertEquals(0, o.code(), o.err());
        List<String> lines = Files.readAllLines(out.resolve("runs.csv"));
        assertEquals(ResultsCsv.TWO_SIDED_HEADER, lines.get(0));
        assertTrue(lines.get(0).endsWith(",arrival_steps,attacker_strategy"), lines.get(0));
        assertEquals(1 + 2 * 2 * 2 * 3, lines.size(), "ratios x seeds x defences x attackers");
        assertTrue(Files.readAllLines(out.resolve("timings.csv")).get(0).endsWith(",simulation_ms,attacker_strategy"));
        List<String> record = Files.readAllLines(out.resolve("batch.txt"));
        assertTrue(record.contains("layout=3"), record.toString());
        assertTrue(record.contains("attacker-strategies=fixed,reassign,detour"), record.toString());
        // the fixed rows are the one-sided rows, with the column added
        Path one = dir.resolve("one");
        Path plainDir = Files.createDirectories(dir.resolve("plain"));
        Path plain = scenario(plainDir, "");
        o = Cli.run("experiment", plain.toString(), "--out", one.toString());
        assertEquals(0, o.code(), o.err());
        List<String> oneSided = Files.readAllLines(one.resolve("runs.csv"));
        assertEquals(ResultsCsv.HEADER, oneSided.get(0));
        assertTrue(Files.readAllLines(one.resolve("batch.txt")).contains("layout=2"));
        for (String row : oneSided.subList(1, oneSided.size())) {
            assertTrue(lines.contains(row + ",fixed"), row);
        }
        // resume after losing rows: the same file again, byte for byte
        String whole = Files.readString(out.resolve("runs.csv"));
        Files.writeString(out.resolve("runs.csv"), String.join("\n", lines.subList(0, 10)) + "\n");
        assertEquals(0, Cli.run("experiment", s.toString(), "--out", out.toString(), "--resume").code());
        assertEquals(whole, Files.readString(out.resolve("runs.csv")));

        o = Cli.run("report", out.toString());
        assertEquals(0, o.code(), o.err());
        String report = Files.readString(out.resolve("report.md"));
        assertTrue(report.contains("## Defender x attacker"), report);
        assertTrue(report.contains("| defence | fixed | reassign | detour | worst case | best response |"), report);
        assertTrue(report.contains("Most robust defence: **"), report);
        assertTrue(report.contains("| defence | reassign beats fixed | reassign change | detour beats fixed | detour change |"), report);
        assertTrue(Files.readString(out.resolve("figures").resolve("rooms-greedy.svg")).startsWith("<svg"));
        o = Cli.run("report", dir.resolve("nothing").toString());
        assertEquals(2, o.code());
        assertTrue(o.err().contains("no runs.csv"), o.err());
        o = Cli.run("report", one.toString());
        assertEquals(0, o.code(), o.err());
        assertFalse(Files.readString(one.resolve("report.md")).contains("Defender x attacker"));
    }
}
