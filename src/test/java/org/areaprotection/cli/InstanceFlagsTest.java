package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;
import org.areaprotection.instance.InstanceFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.RunValidator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;
import org.areaprotection.testing.RepoFiles;

/** {@code run --instance / --scen / --defender-scen / --save-instance}, through {@link Main#run}. */
class InstanceFlagsTest {
    static final String MAP = "type octile\nheight 6\nwidth 10\nmap\n..........\n..@@@@....\n..........\n"
            + "....@.....\n....@.....\n..........\n";

    @TempDir
    Path dir;

    private Path map() throws IOException {
        Path p = dir.resolve("m.map");
        Files.writeString(p, MAP);
        return p;
    }

    private static String s(Path p) {
        return p.toString();
    }

    @Test
    void savedInstanceReplaysToAByteIdenticalPlan() throws IOException {
        Path map = map();
        Path inst = dir.resolve("out").resolve("i.instance");
        Path p1 = dir.resolve("p1.txt");
        Path p2 = dir.resolve("p2.txt");
        Outcome first = Cli.run("run", "--map", s(map), "--attackers", "6", "--defenders", "4", "--attacker-area", "0,0,3,5",
                "--defender-area", "6,0,9,5", "--steps", "20", "--seed", "9", "--save-instance", s(inst), "--plan-out", s(p1));
        assertEquals(0, first.code(), first.err());
        assertTrue(Files.readString(inst).contains("\nmap_file=../m.map\n"));
        Outcome again = Cli.run("run", "--instance", s(inst), "--seed", "9", "--plan-out", s(p2));
        assertEquals(0, again.code(), again.err());
        assertEquals(-1, Files.mismatch(p1, p2), "plans differ");
        assertEquals(first.out(), again.out());

        // another seed changes only the strategy's and movers' draws: the instance (starts, targets) stays
        Path p3 = dir.resolve("p3.txt");
        assertEquals(0, Cli.run("run", "--instance", s(inst), "--seed", "10", "--plan-out", s(p3)).code());
        GridMap m = GridMap.load(map);
        PlanFile.Plan a = PlanFile.read(p1, m);
        PlanFile.Plan c = PlanFile.read(p3, m);
        assertArrayEquals(a.starts(), c.starts());
        assertArrayEquals(Arrays.copyOf(a.goals(), 6), Arrays.copyOf(c.goals(), 6)); // the attackers' targets
        assertEquals(Files.readString(inst), InstanceFile.format(InstanceFile.load(inst), "../m.map"));
    }

    @Test
    void prototypeFileRunsThroughInstance() throws IOException {
        Path proto = dir.resolve("proto.map");
        Files.writeString(proto, "type octile\nheight 3\nwidth 5\nmap\n.....\n.@...\n.....\nAgents: \n3\n0,0,4,2,0\n1,2,3\n2,1,0,0,1\n");
        Path plan = dir.resolve("plan.txt");
        Outcome r = Cli.run("run", "--instance", s(proto), "--steps", "12", "--plan-out", s(plan));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().matches("(?s).*\nresult arrived=\\d+ attackers=2 defenders=1 steps=12\n"), r.out());
        // starts in plan order: attackers (4,0), (0,1), then the defender (3,2)
        assertTrue(Files.readAllLines(plan).contains("starts=(4,0),(0,1),(3,2)"));
    }

    @Test
    void scenImportOnAMovingAiMapRunsAndItsPlanValidates() throws IOException {
        Path scen = RepoFiles.movingAi("room-64-64-8-random-1.scen");
        Path plan = dir.resolve("plan.txt");
        Path inst = dir.resolve("room.instance");
        Outcome r = Cli.run("run", "--scen", s(scen), "--attackers", "50", "--defender-scen", s(scen), "--defenders", "30",
                "--steps", "60", "--plan-out", s(plan), "--save-instance", s(inst));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("attackers=50 defenders=30 steps=60"), r.out());
        Instance instance = InstanceFile.load(inst);
        assertEquals("room-64-64-8.map", instance.map().name());
        PlanFile.Plan p = PlanFile.read(plan, instance.map());
        assertEquals(List.of(), RunValidator.check(instance, p.trajectory()));

        // defenders drawn from an area instead, from the seed
        Outcome area = Cli.run("run", "--scen", s(scen), "--attackers", "20", "--defender-area", "0,0,20,20", "--defenders", "10",
                "--steps", "10");
        assertEquals(0, area.code(), area.err());
    }

    @Test
    void malformedFilesAndFlagsGiveOneLineAndExitCode2() throws IOException {
        Path map = map();
        Path bad = dir.resolve("bad.instance");
        Files.writeString(bad, "area-protection-instance 1\nmap_file=m.map\nwidth=10\nheight=6\nsteps=5\nattackers=1\n"
                + "defenders=1\nattacker (0,0) (9,5)\ndefender (3,1)\n");
        assertOneLine(bad + ":9:10: defender 0's start (3,1) is an obstacle", Cli.run("run", "--instance", s(bad)));
        Files.writeString(bad, "area-protection-instance 1\nmap_file=m.map\nwidth=10\nheight=6\nsteps=5\nattackers=2\n"
                + "defenders=0\nattacker (0,0) (9,5)\n");
        assertOneLine(bad + ":9: the file ends after 1 attacker line, but attackers=2 (line 6)", Cli.run("run", "--instance", s(bad)));

        Path scen = dir.resolve("bad.scen");
        Files.writeString(scen, "version 1\n0\tm.map\t10\t6\t0\t0\t9\t5\t14\n0\tm.map\t10\t6\t0\t0\t8\t5\t13\n");
        assertOneLine(scen + ":3:14: attacker 1's start (0,0) is also the start of attacker 0 (line 2)",
                Cli.run("run", "--scen", s(scen), "--attackers", "2", "--defenders", "0"));
        assertOneLine(scen + ":3: 3 attackers need scenario lines 1..3, but the file has 2",
                Cli.run("run", "--scen", s(scen), "--attackers", "3", "--defenders", "0"));
        Files.writeString(scen, "version 1\n0\tm.map\t6\t10\t0\t0\t9\t5\t14\n");
        assertOneLine(scen + ":2:9: map size 6 x 10 (width x height), but map m.map is 10 x 6",
                Cli.run("run", "--scen", s(scen), "--attackers", "1", "--defenders", "0"));

        assertOneLine("--attackers does not go with --instance (the file fixes every agent)",
                Cli.run("run", "--instance", s(bad), "--attackers", "3"));
        assertOneLine("--defender-scen needs --scen (the attackers' scenario)",
                Cli.run("run", "--map", s(map), "--defender-scen", s(scen)));
        assertOneLine(dir.resolve("none.instance") + ": no such file", Cli.run("run", "--instance", s(dir.resolve("none.instance"))));
    }

    private static void assertOneLine(String message, Outcome r) {
        assertEquals(2, r.code(), r.out() + r.err());
        assertEquals("area-protection run: " + message + System.lineSeparator(), r.err());
    }

}
