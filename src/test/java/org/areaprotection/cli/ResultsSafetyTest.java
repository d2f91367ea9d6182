package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/**
 * Nothing is lost or mixed up on {@code --resume} and {@code merge}: refusals are one line with exit code 2
 * and leave every file byte for byte as it was; merges check their inputs before writing.
 */
class ResultsSafetyTest {
    private static final String SCENARIO = TinyScenario.text("1..4", "1:1 1:2", "random greedy bottleneck");

    private static Path scenario(Path dir) throws Exception {
        return TinyScenario.write(dir, SCENARIO);
    }

    private static Outcome experiment(Path scenario, Path out, String... more) {
        List<String> args = new ArrayList<>(List.of("experiment", scenario.toString(), "--out", out.toString(), "--threads", "2"));
        args.addAll(List.of(more));
        return Cli.run(args.toArray(String[]::new));
    }

    private static void refused(Outcome o, String command, String message) {
        assertEquals(2, o.code(), o.err());
        assertEquals(1, o.err().strip().lines().count(), o.err());
        assertTrue(o.err().startsWith("area-protection " + command + ": "), o.err());
        assertTrue(o.err().contains(message), o.err());
    }

    @Test
    void resumeRefusesAFileThatIsNotAResultsFileAndLeavesIt(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Path notes = dir.resolve("notes");
        Files.createDirectories(notes);
        Files.writeString(notes.resolve("runs.csv"), "my notes");
        refused(experiment(s, notes, "--resume"), "experiment", "not a results file");
        assertEquals("my notes", Files.readString(notes.resolve("runs.csv")), "refused, not replaced");

        // an altered header and a last row without newline: refused, and the last row is still there
        Path full = dir.resolve("full");
        assertEquals(0, experiment(s, full).code());
        String text = Files.readString(full.resolve("runs.csv"));
        String altered = text.replaceFirst("arrived", "arrivd").stripTrailing();
        Path bad = dir.resolve("bad");
        Files.createDirectories(bad);
        Files.writeString(bad.resolve("runs.csv"), altered);
        Files.copy(full.resolve("batch.txt"), bad.resolve("batch.txt"));
        refused(experiment(s, bad, "--resume"), "experiment", "not a results file: no column arrived");
        assertEquals(altered, Files.readString(bad.resolve("runs.csv")), "the file keeps its last row");
    }

    @Test
    void resumeOfAnotherBatchIsRefusedAndChangesNothing(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Path out = dir.resolve("out");
        assertEquals(0, experiment(s, out, "--param", "bottleneck.radius=3").code());
        // a kill: the last row never written, the one before it cut short
        Path runs = out.resolve("runs.csv");
        List<String> lines = Files.readAllLines(runs);
        String killed = String.join("\n", lines.subList(0, lines.size() - 2)) + "\n" + lines.get(lines.size() - 2).substring(0, 10);
        Files.writeString(runs, killed);
        byte[] before = Files.readAllBytes(runs);
        byte[] record = Files.readAllBytes(out.resolve("batch.txt"));

        refused(experiment(s, out, "--resume", "--param", "bottleneck.radius=4"), "experiment", "holds another batch (params");
        refused(experiment(s, out, "--resume"), "experiment", "holds another batch (params");
        refused(experiment(s, out, "--resume", "--param", "bottleneck.radius=3", "--strategy", "greedy"), "experiment",
                "holds another batch (strategies");
        refused(experiment(s, out, "--resume", "--param", "bottleneck.radius=3", "--shard", "1/2"), "experiment",
                "holds another batch (");
        Files.writeString(s, SCENARIO.replace("targets = 6,1,9,3", "targets = 7,1,9,3"));
        refused(experiment(s, out, "--resume", "--param", "bottleneck.radius=3"), "experiment", "holds another batch (scenario");
        assertArrayEquals(before, Files.readAllBytes(runs), "runs.csv byte for byte as it was");
        assertArrayEquals(record, Files.readAllBytes(out.resolve("batch.txt")));

        // the same batch resumes, and gives the rows of the uninterrupted run
        Files.writeString(s, SCENARIO.replace("map.rooms.file", "# a comment changes nothing\nmap.rooms.file"));
        Outcome o = experiment(s, out, "--resume", "--param", "bottleneck.radius=3");
        assertEquals(0, o.code(), o.err());
        assertTrue(o.out().contains("24 runs (2 new, 22 already done)"), o.out());
        Path again = dir.resolve("again");
        assertEquals(0, experiment(s, again, "--param", "bottleneck.radius=3").code());
        assertEquals(Files.readString(again.resolve("runs.csv")), Files.readString(runs));
    }

    @Test
    void mergeRefusesAnExistingOutputAndIncompleteOrBrokenShards(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        List<String> shards = new ArrayList<>();
        for (int i = 1; i <= 16; i++) {
            Path d = dir.resolve("s" + i);
            assertEquals(0, experiment(s, d, "--shard", i + "/16").code());
            shards.add(d.toString());
        }
        Path whole = dir.resolve("whole");
        assertEquals(0, experiment(s, whole).code());

        // 2 of 16
        Path out = dir.resolve("out");
        refused(Cli.run("merge", shards.get(0), shards.get(4), "--out", out.toString()), "merge",
                "merge has 2 of 16 shards: missing 2, 3, 4, 6, 7, 8, 9, 10, 11, 12, ... (14 in all)");
        assertFalse(Files.exists(out), "nothing written");
        Outcome partial = Cli.run("merge", shards.get(0), shards.get(4), "--out", out.toString(), "--partial");
        assertEquals(0, partial.code(), partial.err());
        assertTrue(partial.err().contains("missing shards [2, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16] of 16"), partial.err());
        // a partial merge resumes into the whole batch
        assertEquals(0, experiment(s, out, "--resume").code());
        assertEquals(Files.readString(whole.resolve("runs.csv")), Files.readString(out.resolve("runs.csv")));

        // into an existing runs.csv: refused, the file left as it was
        byte[] before = Files.readAllBytes(out.resolve("runs.csv"));
        List<String> all = new ArrayList<>(List.of("merge"));
        all.addAll(shards);
        all.addAll(List.of("--out", out.toString()));
        refused(Cli.run(all.toArray(String[]::new)), "merge", "runs.csv exists");
        assertArrayEquals(before, Files.readAllBytes(out.resolve("runs.csv")));
        Path notResults = dir.resolve("notes");
        Files.createDirectories(notResults);
        Files.writeString(notResults.resolve("runs.csv"), "my notes");
        all.set(all.size() - 1, notResults.toString());
        refused(Cli.run(all.toArray(String[]::new)), "merge", "runs.csv exists");
        assertEquals("my notes", Files.readString(notResults.resolve("runs.csv")));

        // all 16: byte for byte the unsharded file
        Path merged = dir.resolve("merged");
        all.set(all.size() - 1, merged.toString());
        assertEquals(0, Cli.run(all.toArray(String[]::new)).code());
        assertEquals(Files.readString(whole.resolve("runs.csv")), Files.readString(merged.resolve("runs.csv")));

        // a shard of another batch
        Path other = dir.resolve("other");
        assertEquals(0, experiment(s, other, "--shard", "2/16", "--param", "bottleneck.radius=2").code());
        List<String> mixed = new ArrayList<>(all);
        mixed.set(2, other.toString());
        mixed.set(mixed.size() - 1, dir.resolve("m2").toString());
        refused(Cli.run(mixed.toArray(String[]::new)), "merge", "is of another batch than");
        assertFalse(Files.exists(dir.resolve("m2")));
    }

    @Test
    void mergeRefusesEmptyInvalidAndTornInputs(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        assertEquals(0, experiment(s, a, "--shard", "1/2").code());
        assertEquals(0, experiment(s, b, "--shard", "2/2").code());
        Path runs = b.resolve("runs.csv");
        String good = Files.readString(runs);

        Files.writeString(runs, "");
        refused(merge(a, b, dir.resolve("o1")), "merge", "runs.csv: empty, not a results file");

        List<String> lines = new ArrayList<>(good.lines().toList());
        String[] f = lines.get(3).split(",", -1);
        f[8] = "NaN";
        lines.set(3, String.join(",", f));
        Files.writeString(runs, String.join("\n", lines) + "\n");
        refused(merge(a, b, dir.resolve("o2")), "merge", "runs.csv:4: arrived 'NaN': expected a whole number >= 0");

        Files.writeString(runs, good.substring(0, good.length() - 5));
        refused(merge(a, b, dir.resolve("o3")), "merge", "the last line is cut short");
        for (String o : List.of("o1", "o2", "o3")) {
            assertFalse(Files.exists(dir.resolve(o)), o);
        }
        Files.writeString(runs, good);
        assertEquals(0, merge(a, b, dir.resolve("o4")).code());
    }

    @Test
    void filesOfTheFirstLayoutStillResumeAndMerge(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Path whole = dir.resolve("whole");
        assertEquals(0, experiment(s, whole).code());
        String want = Files.readString(whole.resolve("runs.csv"));
        // the same rows as layout 1 wrote them: timings between captured_steps and arrival_steps, no record
        List<String> old = new ArrayList<>();
        old.add("map,placement,ratio,attackers,defenders,strategy,seed,steps,arrived,distance_sum,captured_steps,"
                + "allocation_ms,simulation_ms,arrival_steps");
        List<String> lines = want.lines().toList();
        for (String l : lines.subList(1, lines.size())) {
            int cut = nthComma(l, 11);
            old.add(l.substring(0, cut) + ",1.500,2.250" + l.substring(cut));
        }
        Path legacy = dir.resolve("legacy");
        Files.createDirectories(legacy);
        Files.writeString(legacy.resolve("runs.csv"), String.join("\n", old.subList(0, old.size() - 4)) + "\n", StandardCharsets.UTF_8);
        Path merged = dir.resolve("merged");
        Outcome m = merge(legacy, legacy, merged);
        assertEquals(0, m.code(), m.err());
        assertTrue(m.err().contains("no batch records"), m.err());
        assertTrue(Files.readString(merged.resolve("timings.csv")).contains(",1.500,2.250\n"));

        Outcome o = experiment(s, legacy, "--resume");
        assertEquals(0, o.code(), o.err());
        assertTrue(o.out().contains("(4 new, 20 already done)"), o.out());
        assertEquals(want, Files.readString(legacy.resolve("runs.csv")), "rewritten in the current layout");
        assertTrue(Files.readString(legacy.resolve("timings.csv")).contains(",1.500,2.250\n"), "old timings kept");
    }

    private static int nthComma(String s, int n) {
        int at = -1;
        for (int i = 0; i < n; i++) {
            at = s.indexOf(',', at + 1);
        }
        return at;
    }

    private static Outcome merge(Path a, Path b, Path out) {
        return Cli.run("merge", a.toString(), b.toString(), "--out", out.toString());
    }
}
