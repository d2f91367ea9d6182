package org.areaprotection.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.areaprotection.Params;
import org.areaprotection.scenario.Scenario;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.areaprotection.testing.RepoFiles;
import org.areaprotection.testing.Slow;

/**
 * Pins the committed results: reruns a deterministic sample of the rows of {@code results/NAME/runs.csv}
 * through the same code path as the {@code paper} command ({@link Scenario#load} of
 * {@code scenarios/NAME.scenario}, {@link ScenarioJobs#of} with no extra strategies or parameters,
 * {@link ExperimentRunner#run} with several threads) and requires every column (and the whole line) to be
 * equal to the committed text, so work on the engine's speed cannot change a result unnoticed; and the
 * committed {@code batch.txt} beside each file must be the record {@code paper} writes (so that running
 * {@code paper} leaves the checkout unchanged). The committed files hold no wall times (layout 2).
 *
 * <p>The sample is one run of every (map, placement, ratio, strategy) combination of the file, its seed
 * rotating through the scenario's seeds with the combination's position in the file, so every seed and
 * every combination are met (210 runs of the 2,050, about 10 s on 2 cores; two seeds per combination of
 * the paper's matrix took over 20 s).
 */
@Slow
class CommittedResultsTest {

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = { "paper", "empty-side-by-side", "empty-opposite", "single-orthogonal-rooms" })
    void sampledRowsRerunToTheCommittedValues(String name, @TempDir Path tmp) throws Exception {
        Path root = RepoFiles.root();
        Path csv = root.resolve("results").resolve(name).resolve(ExperimentRunner.RUNS_FILE);
        Path scenarioFile = root.resolve("scenarios").resolve(name + ".scenario");
        // In a checkout the files must be there: a moved or renamed file fails rather than skips.
        assertTrue(Files.isRegularFile(csv), "no committed results " + csv);
        assertTrue(Files.isRegularFile(scenarioFile), "no scenario " + scenarioFile);

        Scenario scenario = Scenario.load(scenarioFile);
        List<Job> jobs = ScenarioJobs.of(scenario, List.of(), Params.empty()); // as PaperReproduction.run
        List<ResultsCsv.Row> committed = ResultsCsv.read(csv);

        // The committed file is the whole experiment: one row per job, nothing else.
        Map<String, Job> jobByKey = new HashMap<>();
        for (Job j : jobs) {
            jobByKey.put(j.key(), j);
        }
        Set<String> committedKeys = new LinkedHashSet<>();
        for (ResultsCsv.Row r : committed) {
            committedKeys.add(r.key());
        }
        assertEquals(jobs.size(), committed.size(), csv + ": rows vs jobs of " + scenarioFile);
        assertEquals(jobByKey.keySet(), committedKeys, csv + ": its keys are not the jobs of " + scenarioFile);
        assertEquals(ResultsCsv.HEADER, Files.readAllLines(csv).get(0), csv + ": not the current layout (no wall times)");
        // and its batch record is what paper writes now (a new version or scenario text means: run paper, commit)
        Path record = csv.resolveSibling(ExperimentRunner.BATCH_FILE);
        assertEquals(Batch.of(jobs, ScenarioJobs.origin(scenario), 1, 1, true), Batch.read(record),
                record + " is not the record of " + scenarioFile + " at version " + Batch.version());

        // Group the committed rows by combination, in file order.
        Map<String, List<ResultsCsv.Row>> byCombination = new LinkedHashMap<>();
        for (ResultsCsv.Row r : committed) {
            byCombination.computeIfAbsent(combination(r), k -> new ArrayList<>()).add(r);
        }
        assertEquals((long) scenario.cells().size() * scenario.strategies().size(), byCombination.size(),
                csv + ": combinations of map, placement, ratio and strategy");

        long[] seeds = scenario.seeds();
        List<ResultsCsv.Row> sample = new ArrayList<>();
        int index = 0;
        for (List<ResultsCsv.Row> rows : byCombination.values()) {
            long seed = seeds[index++ % seeds.length];
            for (ResultsCsv.Row r : rows) {
                if (r.number(Column.SEED) == seed) {
                    sample.add(r);
                }
            }
        }
        assertFalse(sample.isEmpty(), csv + ": empty sample");
        Set<String> covered = new LinkedHashSet<>();
        for (ResultsCsv.Row r : sample) {
            covered.add(combination(r));
        }
        assertEquals(byCombination.keySet(), covered, csv + ": the sample misses combinations");
        assertEquals(byCombination.size(), sample.size(),
                csv + ": sample size");

        rerunAndCompare(sample, jobByKey, tmp.resolve(name), csv);
    }

    /**
     * The two-sided matrix (results/adversarial, scenarios/adversarial.scenario): the file is the whole
     * experiment and its batch record paper's, and a sample of one run per (map, defence, attacker
     * strategy), 60 runs, reruns to the committed lines. The sample walks through the group's rows with a
     * stride prime to their number, so over the groups every cell and every seed is met; pinning one run
     * per (cell, defence, attacker strategy) would be 360 runs, too slow for the suite.
     */
    @Test
    void adversarialSampleRerunsToTheCommittedRows(@TempDir Path tmp) throws Exception {
        Path root = RepoFiles.root();
        Path csv = root.resolve("results").resolve("adversarial").resolve(ExperimentRunner.RUNS_FILE);
        Scenario scenario = Scenario.load(root.resolve("scenarios").resolve("adversarial.scenario"));
        List<Job> jobs = ScenarioJobs.of(scenario, List.of(), Params.empty());
        List<ResultsCsv.Row> committed = ResultsCsv.read(csv);
        Map<String, Job> jobByKey = new HashMap<>();
        for (Job j : jobs) {
            jobByKey.put(j.key(), j);
        }
        Set<String> committedKeys = new LinkedHashSet<>();
        committed.forEach(r -> committedKeys.add(r.key()));
        assertEquals(jobs.size(), committed.size(), csv + ": rows vs jobs");
        assertEquals(jobByKey.keySet(), committedKeys, csv + ": its keys are not the scenario's jobs");
        assertEquals(ResultsCsv.TWO_SIDED_HEADER, Files.readAllLines(csv).get(0), csv + ": not the two-sided layout");
        Path record = csv.resolveSibling(ExperimentRunner.BATCH_FILE);
        assertEquals(Batch.of(jobs, ScenarioJobs.origin(scenario), 1, 1, true), Batch.read(record),
                record + " is not the record of the scenario at version " + Batch.version());

        Map<String, List<ResultsCsv.Row>> groups = new LinkedHashMap<>();
        for (ResultsCsv.Row r : committed) {
            groups.computeIfAbsent(r.get(Column.MAP) + "," + r.strategy() + "," + r.get(Column.ATTACKER_STRATEGY), k -> new ArrayList<>()).add(r);
        }
        assertEquals(scenario.mapNames().size() * scenario.strategies().size() * scenario.attackerStrategies().size(), groups.size(),
                csv + ": groups of map, defence and attacker strategy");
        List<ResultsCsv.Row> sample = new ArrayList<>();
        Set<Long> seeds = new java.util.TreeSet<>();
        Set<String> cells = new java.util.TreeSet<>();
        int g = 0;
        for (List<ResultsCsv.Row> rows : groups.values()) {
            int stride = rows.size() % 7 == 0 ? 11 : 7;
            ResultsCsv.Row r = rows.get((g++ * stride) % rows.size());
            sample.add(r);
            seeds.add(r.number(Column.SEED));
            cells.add(r.get(Column.PLACEMENT) + "," + r.get(Column.RATIO));
        }
        assertEquals(scenario.seeds().length, seeds.size(), "the sample misses seeds");
        assertEquals(scenario.cells().size() / scenario.mapNames().size(), cells.size(), "the sample misses cells");
        rerunAndCompare(sample, jobByKey, tmp.resolve("adversarial"), csv);
    }

    private static void rerunAndCompare(List<ResultsCsv.Row> sample, Map<String, Job> jobByKey, Path out, Path csv) throws Exception {
        List<Job> sampleJobs = new ArrayList<>();
        for (ResultsCsv.Row r : sample) {
            sampleJobs.add(jobByKey.get(r.key()));
        }
        int threads = Math.max(2, Runtime.getRuntime().availableProcessors());
        ExperimentRunner.run(sampleJobs, out, new ExperimentRunner.Options(threads, true, 1, 1), null);
        Map<String, ResultsCsv.Row> rerun = new HashMap<>();
        for (ResultsCsv.Row r : ResultsCsv.read(out.resolve(ExperimentRunner.RUNS_FILE))) {
            rerun.put(r.key(), r);
        }

        List<String> problems = new ArrayList<>();
        for (ResultsCsv.Row want : sample) {
            ResultsCsv.Row got = rerun.get(want.key());
            if (got == null) {
                problems.add(want.key() + ": no row in the rerun");
                continue;
            }
            for (Column c : Column.values()) {
                if (c.role() == Column.Role.TIMING) {
                    continue;
                }
                if (!Objects.equals(want.get(c), got.get(c))) {
                    problems.add(want.key() + ": " + c.header() + " " + difference(want.get(c), got.get(c)));
                    break;
                }
            }
            if (!want.text().equals(got.text())) {
                problems.add(want.key() + ": the line differs");
            }
        }
        if (!problems.isEmpty()) {
            fail(problems.size() + " of " + sample.size() + " sampled runs of " + csv + " differ from the committed rows; first: "
                    + String.join("; ", problems.subList(0, Math.min(5, problems.size()))));
        }
    }

    /** map, placement, ratio, strategy: what every seed of a combination shares. */
    private static String combination(ResultsCsv.Row r) {
        return r.get(Column.MAP) + "," + r.get(Column.PLACEMENT) + "," + r.get(Column.RATIO) + "," + r.strategy();
    }

    /** "committed X, rerun Y", long texts (arrival_steps) cut around their first differing character. */
    private static String difference(String want, String got) {
        if (want.length() <= 40 && got.length() <= 40) {
            return "committed '" + want + "', rerun '" + got + "'";
        }
        int at = 0;
        while (at < want.length() && at < got.length() && want.charAt(at) == got.charAt(at)) {
            at++;
        }
        int from = Math.max(0, at - 15);
        return "differs from character " + at + ": committed '..." + want.substring(from, Math.min(want.length(), at + 25))
                + "', rerun '..." + got.substring(from, Math.min(got.length(), at + 25)) + "'";
    }

}
