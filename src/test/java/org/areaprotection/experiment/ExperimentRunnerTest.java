package org.areaprotection.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ExperimentRunnerTest {
    private static final GridMap MAP = GridMap.fromRows("rooms",
            "@@@@@@@@@@@@@@@@",
            "@.......@......@",
            "@..............@",
            "@.......@......@",
            "@.......@......@",
            "@@@@@@@@@@@@@@@@");

    /** 2 ratios x 6 seeds x 1 strategy = 12 jobs on a small two-room map. */
    static List<Job> jobs() {
        Placement p = new Placement(new Rect(1, 1, 7, 4), new Rect(1, 1, 7, 4), new Rect(9, 1, 14, 4));
        List<Job> jobs = new ArrayList<>();
        for (String ratio : List.of("1:1", "1:2")) {
            int m = 8;
            int n = ratio.equals("1:1") ? 8 : 4;
            for (long seed = 1; seed <= 6; seed++) {
                jobs.add(new Job("rooms", "overlap", ratio, m, n, "greedy", seed, 30, Params.empty(),
                        s -> InstanceGenerator.generate(MAP, p, m, n, 30, s)));
            }
        }
        return jobs;
    }

    private static List<String> rows(Path dir) {
        List<String> out = new ArrayList<>();
        for (ResultsCsv.Row r : ResultsCsv.read(dir.resolve(ExperimentRunner.RUNS_FILE))) {
            out.add(r.text());
        }
        return out;
    }

    @Test
    void oneThreadAndManyGiveTheSameRows(@TempDir Path dir) throws Exception {
        ExperimentRunner.run(jobs(), dir.resolve("one"), new ExperimentRunner.Options(1, false, 1, 1), null);
        ExperimentRunner.run(jobs(), dir.resolve("four"), new ExperimentRunner.Options(4, false, 1, 1), null);
        List<String> one = rows(dir.resolve("one"));
        assertEquals(12, one.size());
        assertEquals(one, rows(dir.resolve("four")));
        String header = Files.readAllLines(dir.resolve("one").resolve("runs.csv")).get(0);
        assertEquals(ResultsCsv.HEADER, header);
    }

    /** The same jobs with another strategy mixed in: runs of uneven length. */
    private static List<Job> mixedJobs() {
        List<Job> jobs = new ArrayList<>();
        for (Job j : jobs()) {
            jobs.add(j);
            jobs.add(new Job(j.map(), j.placement(), j.ratio(), j.attackers(), j.defenders(), "bottleneck", j.seed(), j.steps(),
                    j.params(), j.instance()));
        }
        return jobs;
    }

    @Test
    void batchesSharingOnePoolWriteWhatEachWritesAlone(@TempDir Path dir) throws Exception {
        List<Job> first = mixedJobs();
        List<Job> second = jobs().subList(0, 5);
        ExperimentRunner.run(first, dir.resolve("alone-a"), new ExperimentRunner.Options(1, false, 1, 1), null);
        ExperimentRunner.run(second, dir.resolve("alone-b"), new ExperimentRunner.Options(1, false, 1, 1), null);
        List<ExperimentRunner.Summary> sums = ExperimentRunner.runAll(List.of(
                new ExperimentRunner.Part(first, dir.resolve("pooled-a"), java.util.Map.of()),
                new ExperimentRunner.Part(second, dir.resolve("pooled-b"), java.util.Map.of())),
                new ExperimentRunner.Options(3, false, 1, 1), null);
        assertEquals(List.of(24, 5), List.of(sums.get(0).ran(), sums.get(1).ran()));
        for (String side : List.of("a", "b")) {
            for (String file : List.of(ExperimentRunner.RUNS_FILE, ExperimentRunner.BATCH_FILE)) {
                assertEquals(Files.readString(dir.resolve("alone-" + side).resolve(file)),
                        Files.readString(dir.resolve("pooled-" + side).resolve(file)), side + " " + file);
            }
        }
    }

    @Test
    void resumeAfterAKillCompletesToTheSameRows(@TempDir Path dir) throws Exception {
        ExperimentRunner.run(jobs(), dir.resolve("full"), new ExperimentRunner.Options(2, false, 1, 1), null);
        List<String> full = rows(dir.resolve("full"));
        // Simulate a kill: keep the header and five rows, plus half of the sixth row without its newline.
        Path killed = dir.resolve("killed");
        Files.createDirectories(killed);
        List<String> lines = Files.readAllLines(dir.resolve("full").resolve("runs.csv"));
        StringBuilder partial = new StringBuilder();
        for (int i = 0; i <= 5; i++) {
            partial.append(lines.get(i)).append('\n');
        }
        partial.append(lines.get(6), 0, lines.get(6).length() / 2);
        Files.writeString(killed.resolve("runs.csv"), partial, StandardCharsets.UTF_8);
        Files.copy(dir.resolve("full").resolve(ExperimentRunner.BATCH_FILE), killed.resolve(ExperimentRunner.BATCH_FILE));
        assertThrows(InputException.class,
                () -> ExperimentRunner.run(jobs(), killed, new ExperimentRunner.Options(2, false, 1, 1), null),
                "an existing file is not overwritten without --resume");
        ExperimentRunner.Summary s = ExperimentRunner.run(jobs(), killed, new ExperimentRunner.Options(2, true, 1, 1), null);
        assertEquals(7, s.ran());
        assertEquals(5, s.skipped());
        assertEquals(full, rows(killed));
        // resuming a complete batch runs nothing and changes nothing
        String before = Files.readString(killed.resolve("runs.csv"));
        assertEquals(0, ExperimentRunner.run(jobs(), killed, new ExperimentRunner.Options(2, true, 1, 1), null).ran());
        assertEquals(before, Files.readString(killed.resolve("runs.csv")));
    }

    @Test
    void twoShardsMergedEqualTheUnshardedResult(@TempDir Path dir) throws Exception {
        ExperimentRunner.run(jobs(), dir.resolve("all"), new ExperimentRunner.Options(2, false, 1, 1), null);
        ExperimentRunner.Summary a = ExperimentRunner.run(jobs(), dir.resolve("s1"), new ExperimentRunner.Options(1, false, 1, 2), null);
        ExperimentRunner.Summary b = ExperimentRunner.run(jobs(), dir.resolve("s2"), new ExperimentRunner.Options(1, false, 2, 2), null);
        assertEquals(6, a.jobs());
        assertEquals(6, b.jobs());
        assertTrue(rows(dir.resolve("s1")).stream().noneMatch(rows(dir.resolve("s2"))::contains));
        assertEquals(12, ShardMerge.merge(List.of(dir.resolve("s2"), dir.resolve("s1")), dir.resolve("merged"), false).rows());
        assertEquals(rows(dir.resolve("all")), rows(dir.resolve("merged")));
        assertEquals(Files.readString(dir.resolve("all").resolve("runs.csv")), Files.readString(dir.resolve("merged").resolve("runs.csv")),
                "merged shards equal the unsharded file byte for byte");
        assertEquals(Files.readString(dir.resolve("all").resolve(ExperimentRunner.BATCH_FILE)),
                Files.readString(dir.resolve("merged").resolve(ExperimentRunner.BATCH_FILE)), "and so does the batch record");
    }

    @Test
    void rowsAreSortedCanonically() {
        ResultsCsv.Row ra = RowsForTests.row("m", "p", "1:2", 100, 50, "greedy", 2, 150, 1, "");
        ResultsCsv.Row rb = RowsForTests.row("m", "p", "1:10", 100, 10, "greedy", 1, 150, 1, "");
        assertTrue(ResultsCsv.ORDER.compare(ra, rb) < 0, "1:2 comes before 1:10");
    }
}
