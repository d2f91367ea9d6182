package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.areaprotection.instance.PrototypeFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PrototypeFormatTest {
    private static final Path SET = Path.of("scenarios/crosscheck/instances");

    @Test
    void writesTheCrossCheckFilesBackByteForByte(@TempDir Path dir) throws Exception {
        // these grids use only '.' and '@', so the prototype's own files come back unchanged
        for (String name : new String[] {"empty-32-32-overlap-10-s1", "maze-32-32-2-separated-20-s2", "ruins-overlap-30-s2",
                "orthogonal-rooms-separated-30-s2"}) {
            Path in = SET.resolve(name + ".txt");
            Path out = dir.resolve(name + ".txt");
            Cli.Outcome o = Cli.run("run", "--instance", in.toString(), "--strategy", "random",
                    "--save-instance", out.toString(), "--instance-format", "prototype");
            assertEquals(0, o.code(), o.err());
            assertEquals(Files.readString(in), Files.readString(out), name);
        }
    }

    @Test
    void aDrawnInstanceReadsBackAsTheSameInstance(@TempDir Path dir) throws Exception {
        Path map = dir.resolve("rooms.map");
        Files.writeString(map, "type octile\nheight 5\nwidth 11\nmap\n@@@@@@@@@@@\n@.........@\n@....@....@\n@....T....@\n@@@@@@@@@@@\n");
        Path saved = dir.resolve("drawn.txt");
        Path plain = dir.resolve("drawn.instance");
        Cli.Outcome o = Cli.run("run", "--map", map.toString(), "--attackers", "4", "--defenders", "3",
                "--attacker-area", "1,1,4,3", "--target-area", "6,1,9,3", "--seed", "5",
                "--save-instance", saved.toString(), "--instance-format", "prototype");
        assertEquals(0, o.code(), o.err());
        assertEquals(0, Cli.run("run", "--map", map.toString(), "--attackers", "4", "--defenders", "3",
                "--attacker-area", "1,1,4,3", "--target-area", "6,1,9,3", "--seed", "5", "--save-instance", plain.toString()).code());
        Instance back = PrototypeFile.load(saved);
        Instance original = org.areaprotection.instance.InstanceFile.load(plain);
        assertArrayEquals(original.attackerStarts(), back.attackerStarts());
        assertArrayEquals(original.attackerTargets(), back.attackerTargets());
        assertArrayEquals(original.defenderStarts(), back.defenderStarts());
        assertTrue(Files.readString(saved).contains("Agents: \n7\n0,"), Files.readString(saved));
        // playing the written file gives the drawn instance's result under either semantics
        for (String semantics : new String[] {"standard", "prototype"}) {
            Cli.Outcome a = Cli.run("run", "--instance", saved.toString(), "--semantics", semantics);
            Cli.Outcome b = Cli.run("run", "--instance", plain.toString(), "--semantics", semantics);
            assertEquals(b.lastLine(), a.lastLine(), semantics);
        }
    }

    @Test
    void anUnknownFormatIsOneLineAndExitTwo(@TempDir Path dir) {
        Cli.Outcome o = Cli.run("run", "--instance", SET.resolve("empty-32-32-overlap-10-s1.txt").toString(),
                "--save-instance", dir.resolve("x").toString(), "--instance-format", "json");
        assertEquals(2, o.code());
        assertTrue(o.err().contains("--instance-format: expected instance, scen or prototype, got 'json'"), o.err());
        assertTrue(!Files.exists(dir.resolve("x")));
    }
}
