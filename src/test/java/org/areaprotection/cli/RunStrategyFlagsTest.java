package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/** {@code run --strategy}, {@code --param} and {@code --explain} from the command line. */
class RunStrategyFlagsTest {
    @TempDir
    static Path dir;
    static Path map;

    @BeforeAll
    static void writeMap() throws IOException {
        StringBuilder sb = new StringBuilder("type octile\nheight 11\nwidth 15\nmap\n");
        for (int y = 0; y < 11; y++) {
            sb.append(y == 5 ? "@@@@@@..@@@@@@@" : "...............").append('\n');
        }
        map = dir.resolve("rooms.map");
        Files.writeString(map, sb.toString());
    }

    private static Outcome run(String... extra) {
        List<String> args = new ArrayList<>(List.of("run", "--map", map.toString(), "--attackers", "10", "--defenders", "4",
                "--attacker-area", "0,0,14,1", "--defender-area", "6,6,7,7", "--target-area", "0,9,14,10", "--steps", "40"));
        args.addAll(List.of(extra));
        return Cli.run(args);
    }

    @Test
    void explainPrintsTheBottleneckAndKeepsTheResultLineLast() {
        Outcome o = run("--strategy", "bottleneck", "--explain", "--param", "bottleneck.radius=8");
        assertEquals(0, o.code(), o.err());
        assertTrue(o.out().contains("\nallocation:\n"), o.out());
        assertTrue(o.out().contains("bottleneck.radius=8"), o.out());
        assertTrue(o.out().contains("  bottleneck 1: (6,5) (7,5) [2 cells]"), o.out());
        List<String> lines = o.outLines();
        assertEquals("result arrived=0 attackers=10 defenders=4 steps=40", lines.get(lines.size() - 1));
    }

    @Test
    void withoutExplainNoAllocationIsPrinted() {
        Outcome o = run("--strategy", "strict-greedy");
        assertEquals(0, o.code(), o.err());
        assertEquals(2, o.outLines().size(), o.out());
    }

    @Test
    void badStrategyOrParameterIsOneLineAndExitCodeTwo() {
        String[][] cases = {
            {"--strategy", "nope"},
            {"--strategy", "bottleneck", "--param", "bottleneck.radius"},
            {"--strategy", "bottleneck", "--param", "bottleneck.raduis=3"},
            {"--strategy", "bottleneck", "--param", "bottleneck.radius=-1"},
            {"--strategy", "bottleneck", "--param", "bottleneck.stopAtFirstMiss=maybe"},
        };
        String[] expected = {
            "area-protection run: unknown strategy 'nope' (known: random, greedy, strict-greedy, bottleneck, min-cut, multi-stage)",
            "area-protection run: --param bottleneck.radius: expected key=value, e.g. bottleneck.radius=8",
            "area-protection run: unknown parameter bottleneck.raduis for bottleneck (known: bottleneck.borderBlocked, ",
            "area-protection run: parameter bottleneck.radius=-1: must be in 1..100",
            "area-protection run: parameter bottleneck.stopAtFirstMiss=maybe: expected true or false",
        };
        for (int i = 0; i < cases.length; i++) {
            Outcome o = run(cases[i]);
            assertEquals(2, o.code(), String.join(" ", cases[i]));
            assertEquals(1, o.err().lines().count(), o.err());
            assertTrue(o.err().startsWith(expected[i]), o.err());
            assertEquals("", o.out());
        }
    }
}
