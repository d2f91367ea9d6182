package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.instance.InstanceBuilder;
import org.areaprotection.instance.InstanceFile;
import org.areaprotection.instance.ScenFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;
import org.areaprotection.testing.RepoFiles;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The small command-line features: --version, a misspelt command, replay without --map, --save-instance formats, progress. */
class CommandLineGapsTest {
    @TempDir
    Path dir;

    @Test
    void versionIsTheBuildsVersion() throws Exception {
        Outcome o = Cli.run("--version");
        assertEquals(0, o.code());
        String pom = Files.readString(RepoFiles.file("pom.xml"));
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("<artifactId>area-protection</artifactId>\\s*<version>([^<]+)</version>").matcher(pom);
        assertTrue(m.find(), "no project version in pom.xml");
        String version = m.group(1);
        assertEquals("area-protection " + version + "\n", o.out().replace("\r", ""));
    }

    @Test
    void aMisspeltCommandSuggestsTheNearest() {
        Outcome o = Cli.run("rnu", "--map", "x.map");
        assertEquals(2, o.code());
        assertEquals(List.of("area-protection: unknown command 'rnu'; did you mean 'run'?"), o.errLines());
        assertEquals(List.of("area-protection: unknown command 'repaly'; did you mean 'replay'?"), Cli.run("repaly").errLines());
        Outcome far = Cli.run("simulate");
        assertEquals(2, far.code());
        assertTrue(far.err().startsWith("area-protection: unknown command 'simulate'; commands: paper, run,"), far.err());
        assertEquals("merge", Main.nearest("mrege", List.of("run", "merge")));
        assertEquals(1, Main.editDistance("rnu", "run"));
    }

    @Test
    void replayFindsTheMapThePlanNames() throws Exception {
        Path plan = dir.resolve("room.plan");
        Outcome run = Cli.run("run", "--map", RepoFiles.movingAi("room-64-64-8.map").toString(), "--attackers", "10", "--defenders", "5",
                "--steps", "15", "--plan-out", plan.toString(), "--gif", dir.resolve("a.gif").toString());
        assertEquals(0, run.code(), run.err());
        // the plan names room-64-64-8.map: found under maps/movingai/ of the working directory (the repository)
        Outcome replay = Cli.run("replay", "--plan", plan.toString(), "--gif", dir.resolve("b.gif").toString());
        assertEquals(0, replay.code(), replay.err());
        assertArrayEquals(Files.readAllBytes(dir.resolve("a.gif")), Files.readAllBytes(dir.resolve("b.gif")));

        Files.writeString(plan, Files.readString(plan).replaceFirst("map_file=room-64-64-8.map", "map_file=nowhere.map"));
        Outcome missing = Cli.run("replay", "--plan", plan.toString(), "--ascii");
        assertEquals(2, missing.code());
        assertEquals(List.of("area-protection replay: " + plan + ":1:10: map 'nowhere.map' not found beside the plan, in the"
                + " working directory, maps/ or maps/movingai/; give --map"), missing.errLines());
    }

    @Test
    void saveInstanceWorksWithAScenarioCellAndReplaysTheSameRun() throws Exception {
        Path inst = dir.resolve("ruins.instance");
        Outcome cell = Cli.run("run", "--scenario", "scenarios/paper.scenario", "--map-name", "ruins", "--placement", "separated",
                "--ratio", "1:2", "--seed", "3", "--save-instance", inst.toString());
        assertEquals(0, cell.code(), cell.err());
        Outcome again = Cli.run("run", "--instance", inst.toString(), "--seed", "3");
        assertEquals(0, again.code(), again.err());
        assertEquals(cell.lastLine(), again.lastLine());
        assertEquals("ruins.map", InstanceFile.load(inst).map().name());
    }

    @Test
    void saveInstanceAsScenWritesTheAttackersAsAMovingAiScenario() throws Exception {
        Path map = dir.resolve("m.map");
        Files.writeString(map, "type octile\nheight 3\nwidth 5\nmap\n.....\n.@@@.\n.....\n");
        Path scen = dir.resolve("out.scen");
        Outcome o = Cli.run("run", "--map", map.toString(), "--attackers", "2", "--defenders", "1", "--steps", "5",
                "--save-instance", scen.toString(), "--instance-format", "scen");
        assertEquals(0, o.code(), o.err());
        List<String> lines = Files.readAllLines(scen);
        assertEquals("version 1", lines.get(0));
        assertEquals(3, lines.size());
        // read back: the same attackers, and the length column is the 4-connected distance
        Instance saved = ScenFile.read(scen).instance(org.areaprotection.grid.GridMap.load(map), 2, 5);
        ScenFile.Entry first = ScenFile.read(scen).entries().get(0);
        String[] cols = lines.get(1).split("\t");
        assertEquals("m.map", cols[1]);
        int length = Integer.parseInt(cols[8]);
        assertEquals(saved.map().distances().between(saved.attackerStart(0), saved.attackerTarget(0)), length);
        assertEquals(length / 4, first.bucket());

        Instance byHand = new InstanceBuilder(org.areaprotection.grid.GridMap.load(map)).steps(5).attacker(0, 0, 4, 2).build();
        assertEquals("version 1\n1\tm.map\t5\t3\t0\t0\t4\t2\t6\n", ScenFile.format(byHand, "m.map"));

        Outcome bad = Cli.run("run", "--map", map.toString(), "--attackers", "1", "--defenders", "0", "--instance-format", "csv",
                "--save-instance", scen.toString());
        assertEquals(List.of("area-protection run: --instance-format: expected instance, scen or prototype, got 'csv'"), bad.errLines());
        Outcome alone = Cli.run("run", "--map", map.toString(), "--attackers", "1", "--defenders", "0", "--instance-format", "scen");
        assertEquals(List.of("area-protection run: --instance-format needs --save-instance FILE"), alone.errLines());
    }

    @Test
    void progressIsQuietOnShortRunsThenALineEveryInterval() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream err = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        long[] now = {0};
        StepProgress p = new StepProgress(err, 150, () -> now[0], 0, 3_000, 5_000);
        now[0] = 2_999;
        p.accept(10); // within the quiet time
        now[0] = 3_000_000_000L;
        p.accept(30); // after 3 s (clock in ns): a line
        now[0] = 3_000_000_000L + 4_000;
        p.accept(31); // before the next interval: nothing
        now[0] = 3_000_000_000L + 5_000;
        p.accept(32);
        now[0] = 9_000_000_000L;
        p.accept(150); // the last step: the result line follows anyway
        assertEquals(List.of("run: step 30/150, 3 s, about 12 s left", "run: step 32/150, 3 s, about 11 s left"),
                bytes.toString(StandardCharsets.UTF_8).lines().toList());
    }

    @Test
    void benchPartsRefuseBadInputWithOneLine() {
        Outcome small = Cli.run("bench", "--only", "allocation", "--map", "maps/ruins.map");
        assertEquals(2, small.code());
        assertEquals(List.of("area-protection bench: --map maps/ruins.map: the allocation part needs a map of at least 512 x 512, got 71 x 61"),
                small.errLines());
        Outcome strategy = Cli.run("bench", "--only", "allocation", "--strategy", "nope");
        assertEquals(2, strategy.code());
        assertEquals(1, strategy.errLines().size(), strategy.err());
        assertTrue(strategy.err().contains("nope"), strategy.err());
        assertEquals(2, Cli.run("bench", "--only", "allocation", "--seeds", "zero").code());
    }
}
