package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.experiment.ResultsCsv;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

class ExperimentCommandTest {
    private static final String MAP = "type octile\nheight 5\nwidth 11\nmap\n"
            + "@@@@@@@@@@@\n@.........@\n@....@....@\n@....@....@\n@@@@@@@@@@@\n";
    static final String SCENARIO = """
            name = tiny
            attackers = 4
            steps = 20
            seeds = 1..3
            ratios = 1:1 1:2
            strategies = random greedy
            placements = overlap
            maps = rooms
            map.rooms.file = rooms.map
            map.rooms.overlap.attackers = 1,1,4,3
            map.rooms.overlap.defenders = 1,1,4,3
            map.rooms.overlap.targets = 6,1,9,3
            """;

    private static Path scenario(Path dir) throws Exception {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Path s = dir.resolve("tiny.scenario");
        Files.writeString(s, SCENARIO);
        return s;
    }

    private static List<String> rows(Path dir) {
        List<String> out = new ArrayList<>();
        for (ResultsCsv.Row r : ResultsCsv.read(dir.resolve("runs.csv"))) {
            out.add(r.text());
        }
        return out;
    }

    @Test
    void runsEveryCellSeedAndStrategyAndShardsMergeToTheSame(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Outcome full = Cli.run("experiment", s.toString(), "--out", dir.resolve("full").toString(), "--threads", "2");
        assertEquals(0, full.code(), full.err());
        List<String> all = rows(dir.resolve("full"));
        assertEquals(2 * 3 * 2, all.size());
        assertTrue(all.get(0).startsWith("rooms,overlap,1:1,4,4,greedy,1,20,"), all.get(0));
        assertTrue(all.stream().anyMatch(r -> r.startsWith("rooms,overlap,1:2,4,2,random,3,20,")));

        Outcome again = Cli.run("experiment", s.toString(), "--out", dir.resolve("full").toString());
        assertEquals(2, again.code());
        assertTrue(again.err().contains("exists: add --resume"), again.err());
        assertEquals(0, Cli.run("experiment", s.toString(), "--out", dir.resolve("full").toString(), "--resume").code());
        assertEquals(all, rows(dir.resolve("full")));

        for (String shard : List.of("1/2", "2/2")) {
            Outcome o = Cli.run("experiment", s.toString(), "--out", dir.resolve("s" + shard.charAt(0)).toString(),
                    "--shard", shard, "--threads", "1");
            assertEquals(0, o.code(), o.err());
        }
        Outcome merged = Cli.run("merge", dir.resolve("s1").toString(), dir.resolve("s2").toString(),
                "--out", dir.resolve("merged").toString());
        assertEquals(0, merged.code(), merged.err());
        assertEquals(all, rows(dir.resolve("merged")));
    }

    @Test
    void badFlagsAreOneLineAndExitTwo(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Outcome o = Cli.run("experiment", s.toString(), "--out", dir.resolve("x").toString(), "--shard", "3/2");
        assertEquals(2, o.code());
        assertEquals("area-protection experiment: --shard '3/2': expected i/n with 1 <= i <= n, e.g. 2/8", o.err().strip());
        o = Cli.run("experiment", s.toString(), "--out", dir.resolve("x").toString(), "--strategy", "nope");
        assertEquals(2, o.code());
        assertTrue(o.err().contains("unknown strategy 'nope'"), o.err());
        assertEquals(2, Cli.run("experiment", "--out", "x").code());
        assertEquals(2, Cli.run("merge", dir.resolve("none").toString(), "--out", dir.resolve("m").toString()).code());
    }
}
