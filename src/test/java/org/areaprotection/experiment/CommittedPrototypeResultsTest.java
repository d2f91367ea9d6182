package org.areaprotection.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.areaprotection.Params;
import org.areaprotection.report.PaperReproduction;
import org.areaprotection.report.SemanticsComparison;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;
import org.junit.jupiter.api.Test;

/**
 * Pins the committed prototype-semantics matrix ({@code results/prototype/paper/runs.csv}, written by
 * {@code paper --semantics prototype}): one run of each (map, paper strategy), placement, ratio and
 * seed rotating, rerun under {@link Semantics#PROTOTYPE} must give the committed line.
 */
class CommittedPrototypeResultsTest {
    @Test
    void sampledPrototypeRowsRerunToTheCommittedValues() {
        Path csv = Path.of("results", SemanticsComparison.DIR, PaperReproduction.MATRIX, ExperimentRunner.RUNS_FILE);
        assumeTrue(Files.isDirectory(Path.of("results")) && Files.isRegularFile(Path.of("pom.xml")), "not in a checkout");
        assertTrue(Files.isRegularFile(csv), "no committed prototype results " + csv);
        Scenario scenario = Scenario.load(Path.of("scenarios", PaperReproduction.MATRIX + ".scenario"));
        Map<String, Job> jobs = new HashMap<>();
        for (Job j : ScenarioJobs.of(scenario, List.of(), Params.empty())) {
            jobs.put(j.key(), j);
        }
        List<ResultsCsv.Row> committed = ResultsCsv.read(csv);
        assertEquals(jobs.size(), committed.size(), csv + ": one row per job of the paper matrix");
        List<String> placements = List.of("overlap", "separated");
        List<String> ratios = List.of("1:1", "1:2", "1:10");
        int k = 0;
        List<String> problems = new ArrayList<>();
        for (String map : List.of("orthogonal-rooms", "ruins", "waterfront", "dark-forest")) {
            for (String strategy : List.of("random", "greedy", "bottleneck")) {
                String placement = placements.get(k % 2);
                String ratio = ratios.get(k % 3);
                long seed = 1 + k % 10;
                k++;
                ResultsCsv.Row want = committed.stream().filter(r -> r.get(Column.MAP).equals(map) && r.strategy().equals(strategy)
                        && r.get(Column.PLACEMENT).equals(placement) && r.get(Column.RATIO).equals(ratio)
                        && r.number(Column.SEED) == seed).findFirst().orElseThrow();
                Job job = jobs.get(want.key());
                String got = ResultsCsv.Row.of(job, ExperimentRunner.play(job, Semantics.PROTOTYPE)).text();
                if (!got.equals(want.text())) {
                    problems.add(want.key() + ": committed " + want.text() + ", rerun " + got);
                }
            }
        }
        assertEquals(List.of(), problems);
    }
}
