package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.areaprotection.InputException;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.experiment.Tuning;
import org.areaprotection.grid.GridMap;
import org.areaprotection.move.MoverParameters;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/**
 * The parameters' declarations are the one source: the library, the command line, the scenario parser,
 * {@code tune}, {@code run --help} and the README's tables all follow them, and every mistake is found
 * before any output file is created.
 */
class ParametersTest {
    private static final String SCENARIO = TinyScenario.text("1..2", "1:1", "random greedy");

    @Test
    void theSimulationRefusesAMisspeltMoverKeyNamingIt() {
        GridMap map = GridMap.fromRows("t", "....", "....");
        Instance inst = new Instance(map, new int[] {0}, new int[] {3}, new int[] {4}, 5);
        Simulation sim = new Simulation(inst, Strategies.create("greedy", Params.empty()), 1);
        InputException e = assertThrows(InputException.class, () -> sim.params(Params.empty().with("move.repairAftr=2")));
        assertTrue(e.getMessage().startsWith("unknown parameter move.repairAftr for move (known: "), e.getMessage());
        e = assertThrows(InputException.class, () -> sim.params(Params.empty().with("bottleneck.radius=0")));
        assertEquals("parameter bottleneck.radius=0: must be in 1..100", e.getMessage());
        sim.params(Params.empty().with("move.repairAfter=2").with("bottleneck.radius=4")).run();
    }

    @Test
    void everyDeclarationIsOwnedOnceAndInOneKeyStyle() {
        Set<String> keys = new TreeSet<>();
        for (Parameter p : Strategies.runParameters()) {
            assertTrue(keys.add(p.key()), p.key() + " declared twice");
            assertTrue(p.owner().equals("move") || Strategies.names().contains(p.owner())
                    || org.areaprotection.attack.AttackerStrategies.names().contains(p.owner()), p.key());
            assertTrue(p.key().matches("[a-z-]+\\.[a-z][A-Za-z0-9]*"), p.key());
        }
        assertEquals(MoverParameters.ALL, Strategies.runParameters().subList(0, 4));
    }

    @Test
    void theReadmeTablesAreTheDeclarations() throws Exception {
        String readme = Files.readString(Path.of("README.md"));
        for (Parameter p : Strategies.runParameters()) {
            assertTrue(readme.contains(p.markdownRow() + "\n"), "README lacks the row\n" + p.markdownRow());
        }
        Matcher m = Pattern.compile("(?m)^\\| `([a-z-]+)\\.([A-Za-z0-9-]+)` \\|").matcher(readme);
        Set<String> declared = new TreeSet<>();
        Strategies.runParameters().forEach(p -> declared.add(p.key()));
        List<String> stray = new ArrayList<>();
        while (m.find()) {
            boolean owner = m.group(1).equals("move") || Strategies.names().contains(m.group(1))
                    || org.areaprotection.attack.AttackerStrategies.names().contains(m.group(1));
            if (owner && !declared.contains(m.group(1) + "." + m.group(2))) {
                stray.add(m.group(1) + "." + m.group(2));
            }
        }
        assertEquals(List.of(), stray, "README rows for parameters no component declares");
    }

    @Test
    void runHelpAndTuneFollowTheDeclarations() {
        Outcome help = Cli.run("run", "--help");
        assertEquals(0, help.code());
        for (Parameter p : Strategies.runParameters()) {
            assertTrue(help.out().contains(p.key()) && help.out().contains(p.help()), p.key());
        }
        for (String strategy : Strategies.names()) {
            Set<String> want = new TreeSet<>();
            Strategies.entries().get(strategy).parameters().forEach(p -> want.add(p.key()));
            MoverParameters.ALL.forEach(p -> want.add(p.key()));
            assertEquals(want, Tuning.tunableKeys(strategy), strategy);
        }
    }

    @Test
    void aBadValueForAParameterTheStrategyDoesNotReadIsRefused(@TempDir Path dir) throws Exception {
        Outcome o = Cli.run("run", "--map", write(dir).resolve("rooms.map").toString(), "--attackers", "2",
                "--defenders", "2", "--strategy", "greedy", "--param", "bottleneck.radius=NaN");
        assertEquals(2, o.code(), o.err());
        assertEquals("area-protection run: parameter bottleneck.radius=NaN: not an integer\n", o.err());

        Path s = write(dir);
        Files.writeString(s, SCENARIO + "param.bottleneck.radius = 0\n");
        o = Cli.run("experiment", s.toString(), "--out", dir.resolve("a").toString());
        assertEquals(2, o.code(), o.err());
        assertEquals("area-protection experiment: " + s + ":13:27: parameter bottleneck.radius=0: must be in 1..100\n", o.err());
        assertFalse(Files.exists(dir.resolve("a")), "nothing created");
    }

    @Test
    void everyScenarioOrParameterErrorIsFoundBeforeAnyOutputFile(@TempDir Path dir) throws Exception {
        Path s = write(dir);
        String[][] cases = {
            {"param.move.repairAfter = 0\n", "parameter move.repairAfter=0: must be in 1..1000000"},
            {"param.move.avoidSettled = maybe\n", "parameter move.avoidSettled=maybe: expected true or false"},
            {"param.move.fieldBudget = -1\n", "parameter move.fieldBudget=-1: must be >= 0"},
            {"param.min-cut.race-margin = 2\n", "parameter min-cut.race-margin is now called min-cut.raceMargin"},
        };
        int i = 0;
        for (String[] c : cases) {
            Files.writeString(s, SCENARIO + c[0]);
            Path out = dir.resolve("out" + i++);
            Outcome o = Cli.run("experiment", s.toString(), "--out", out.toString());
            assertEquals(2, o.code(), c[0] + o.err());
            assertEquals(1, o.err().strip().lines().count(), o.err());
            assertTrue(o.err().contains(s + ":13:") && o.err().contains(c[1]), o.err());
            assertFalse(Files.exists(out), c[0] + ": nothing created");
        }
        Files.writeString(s, SCENARIO.replace("ratios = 1:1", "ratios = 2147483647:1"));
        Path out = dir.resolve("overflow");
        Outcome o = Cli.run("experiment", s.toString(), "--out", out.toString());
        assertEquals(2, o.code(), o.err());
        assertEquals("area-protection experiment: " + s + ":5:10: ratio 2147483647:1 gives 8589934588 defenders for 4 attackers, "
                + "more than 2147483647\n", o.err());
        assertFalse(Files.exists(out));
        o = Cli.run("experiment", write(dir).toString(), "--out", out.toString(), "--param", "move.lazyExact=sometimes");
        assertEquals(2, o.code(), o.err());
        assertFalse(Files.exists(out));
    }

    private static Path write(Path dir) throws Exception {
        return TinyScenario.write(dir, SCENARIO);
    }
}
