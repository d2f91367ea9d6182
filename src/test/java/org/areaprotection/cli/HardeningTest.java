package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.RepoFiles;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hostile command lines (issue 19): each must end with exit code 2, one line on stderr without a stack
 * trace, and no file left behind, not even one of the outputs that could have been written.
 */
class HardeningTest {
    static final String ROOMS = RunCommandTest.ROOMS;

    /** Exit 2, one line containing {@code fragment}, no trace. */
    static String refused(Cli.Outcome o, String fragment) {
        assertEquals(2, o.code(), o.out() + o.err());
        String err = o.err();
        assertTrue(err.endsWith("\n") && err.indexOf('\n') == err.length() - 1, "one line: " + err);
        assertFalse(err.contains("Exception") || err.contains("\tat "), err);
        assertTrue(err.contains(fragment), "'" + fragment + "' in " + err);
        return err;
    }

    /** The files below {@code dir}, relative, sorted. */
    static List<String> files(Path dir) throws IOException {
        List<String> out = new ArrayList<>();
        try (Stream<Path> s = Files.walk(dir)) {
            s.filter(p -> !p.equals(dir)).forEach(p -> out.add(dir.relativize(p).toString()));
        }
        out.sort(null);
        return out;
    }

    private static Path rooms(Path dir) throws IOException {
        return Files.writeString(dir.resolve("rooms.map"), ROOMS);
    }

    private static String[] run(Path map, String... more) {
        List<String> a = new ArrayList<>(List.of("run", "--map", map.toString(), "--attackers", "4", "--defenders", "3",
                "--attacker-area", "1,1,4,3", "--target-area", "6,1,9,3", "--steps", "8"));
        a.addAll(List.of(more));
        return a.toArray(new String[0]);
    }

    @Test
    void aStrategyRepeatedOnTheCommandLineIsRefused(@TempDir Path dir) throws IOException {
        Path scenario = RepoFiles.file("scenarios/single-orthogonal-rooms.scenario");
        Path out = dir.resolve("x");
        refused(Cli.run("experiment", scenario.toString(), "--out", out.toString(), "--strategy", "greedy,greedy"),
                "strategy 'greedy' listed twice");
        refused(Cli.run("experiment", scenario.toString(), "--out", out.toString(), "--strategy", "greedy,,random"),
                "empty name");
        assertFalse(Files.exists(out));
    }

    @Test
    void anUnknownStrategyOnAScenarioLineNamesTheFileAndLine(@TempDir Path dir) throws IOException {
        Path scenario = RepoFiles.file("scenarios/single-orthogonal-rooms.scenario");
        String text = Files.readString(scenario).replaceFirst("(?m)^strategies *=.*$", "strategies = greedy nosuch");
        Path copy = Files.writeString(dir.resolve("s.scenario"), text.replace("../maps/", scenario.toAbsolutePath().getParent().getParent() + "/maps/"));
        int line = text.substring(0, text.indexOf("strategies = greedy nosuch")).split("\n", -1).length;
        refused(Cli.run("experiment", copy.toString(), "--out", dir.resolve("o").toString()),
                copy + ":" + line + ": unknown strategy 'nosuch'");
        assertFalse(Files.exists(dir.resolve("o")));
    }

    @Test
    void saveInstanceWithAnUnusableNameIsOneLine(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        refused(Cli.run(run(map, "--save-instance", map.resolve("x.inst").toString())), "is not a folder");
        Path odd = Files.writeString(dir.resolve("line\nbreak.map"), ROOMS);
        refused(Cli.run(run(odd, "--save-instance", dir.resolve("a.inst").toString())), "a line break in the name");
        refused(Cli.run(run(odd, "--plan-out", dir.resolve("a.plan").toString())), "a line break in the name");
        assertEquals(List.of("line\nbreak.map", "rooms.map"), files(dir));
    }

    @Test
    void aSmallPlanClaimingHugeSizesIsRefusedBeforeAnythingIsAllocated(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        Path plan = dir.resolve("p.plan");
        assertEquals(0, Cli.run(run(map, "--plan-out", plan.toString())).code());
        String good = Files.readString(plan);
        Files.writeString(plan, good.replace("agents=7", "agents=2000000000").replace("attackers=4", "attackers=1999999997"));
        refused(Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--ascii"), "pairs, expected 2000000000");
        Files.writeString(plan, good.replace("steps=8", "steps=1000000000"));
        refused(Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--ascii"),
                "plan ends after 17 configuration lines, steps=1000000000 needs 2000000001");
        Files.writeString(plan, good.replace("steps=8", "steps=2147483647"));
        String err = refused(Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--ascii"), "needs 4294967295");
        assertFalse(err.matches("(?s).*[ (=]-\\d.*"), err); // no overflowed count in the message
    }

    @Test
    void anInvalidLaterFlagLeavesNoInstanceFile(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        String inst = dir.resolve("i.inst").toString();
        String plan = dir.resolve("o/p.plan").toString();
        refused(Cli.run(run(map, "--save-instance", inst, "--gif", dir.resolve("g.gif").toString(), "--gif-every", "0")),
                "--gif-every '0': must be at least 1");
        refused(Cli.run(run(map, "--save-instance", inst, "--gif", dir.resolve("g.gif").toString(), "--gif-delay", "5")),
                "--gif-delay");
        refused(Cli.run(run(map, "--save-instance", inst, "--png", dir.resolve("g.png").toString(), "--cell-size", "900")),
                "--cell-size");
        refused(Cli.run(run(map, "--save-instance", inst, "--ascii", "--at", "99")), "--at 99");
        refused(Cli.run(run(map, "--save-instance", inst, "--plan-out", plan, "--param", "move.repairAfter=-5")),
                "move.repairAfter");
        assertEquals(List.of("rooms.map"), files(dir));
    }

    @Test
    void aPictureThatCannotBeWrittenTakesThePlanAndTheInstanceWithIt(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        Path blocker = Files.writeString(dir.resolve("blocker"), "a file, not a folder");
        // min-cut holds groups, so --plan-out would also write p.plan.groups
        Cli.Outcome o = Cli.run(run(map, "--strategy", "min-cut", "--save-instance", dir.resolve("i.inst").toString(),
                "--plan-out", dir.resolve("new/p.plan").toString(), "--gif", blocker.resolve("g.gif").toString()));
        refused(o, "is not a folder");
        assertEquals(List.of("blocker", "rooms.map"), files(dir));
        // the same command with a writable GIF writes all four files
        assertEquals(0, Cli.run(run(map, "--strategy", "min-cut", "--save-instance", dir.resolve("i.inst").toString(),
                "--plan-out", dir.resolve("new/p.plan").toString(), "--gif", dir.resolve("g.gif").toString())).code());
        assertEquals(List.of("blocker", "g.gif", "i.inst", "new", "new/p.plan", "new/p.plan.groups", "rooms.map"), files(dir));

        Path plan = dir.resolve("new/p.plan");
        refused(Cli.run("replay", "--map", map.toString(), "--plan", plan.toString(), "--gif", dir.resolve("r.gif").toString(),
                "--png", blocker.resolve("r.png").toString()), "is not a folder");
        assertFalse(Files.exists(dir.resolve("r.gif")));
    }

    @Test
    void aHugeDefenderCountWithADefenderScenarioIsRefused(@TempDir Path dir) throws IOException {
        Path map = Files.writeString(dir.resolve("m.map"), "type octile\nheight 6\nwidth 10\nmap\n" + "..........\n".repeat(6));
        Path scen = Files.writeString(dir.resolve("s.scen"), "version 1\n0\tm.map\t10\t6\t0\t0\t9\t5\t14\n0\tm.map\t10\t6\t1\t0\t8\t5\t13\n");
        refused(Cli.run("run", "--scen", scen.toString(), "--map", map.toString(), "--attackers", "1", "--defenders",
                "2147483647", "--defender-scen", scen.toString()), "2147483647 defenders need scenario lines 2..2147483648");
    }

    @Test
    void aFlagDoesNotSwallowTheNextFlag(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        refused(Cli.run(run(map, "--plan-out", "--verbose")), "--plan-out needs a value, found the flag '--verbose'");
        assertEquals(List.of("rooms.map"), files(dir));
        refused(Cli.run("run", "--map", ""), "--map needs a value, got an empty one");
    }

    @Test
    void whatIsEchoedStaysOnOneLineAndPrintable(@TempDir Path dir) throws IOException {
        Path map = rooms(dir);
        String err = refused(Cli.run(run(map, "--steps", "12\nnext line")), "--steps '12\\nnext line': not an integer");
        err = refused(Cli.run(run(map, "--seed", "\u0007\u001b[31m\u0000")), "--seed '\\x07\\x1b[31m\\x00'");
        assertFalse(err.chars().anyMatch(c -> c < 0x20 && c != '\n'), err);
        Path binary = dir.resolve("bin.map");
        Files.write(binary, new byte[] {'t', 'y', 'p', 'e', ' ', 1, 2, 27, '\n', (byte) 0xff, 0, '\r', '\n'});
        err = refused(Cli.run("run", "--map", binary.toString()), "bin.map");
        assertFalse(err.chars().anyMatch(c -> c < 0x20 && c != '\n'), err);
    }

    @Test
    void theScaleBenchRefusesBadStrategiesBeforeAnyRun() {
        refused(Cli.run("bench", "--only", "scale", "--strategy", "greedy,nope"), "unknown strategy 'nope'");
        refused(Cli.run("bench", "--only", "scale", "--strategy", "greedy,greedy"), "listed twice");
        refused(Cli.run("bench", "--strategy", "greedy"), "--strategy goes with --only allocation or --only scale");
    }

    @Test
    void theAttackBenchRefusesBadParametersBeforeAnyRun() {
        refused(Cli.run("bench", "--only", "attack", "--param", "reassign.evry=3"), "unknown parameter reassign.evry for reassign");
        refused(Cli.run("bench", "--only", "attack", "--param", "reassign.minGap=0"), "reassign.minGap");
        refused(Cli.run("bench", "--only", "run", "--param", "reassign.every=3"), "--param goes with --only allocation or --only attack");
    }
}
