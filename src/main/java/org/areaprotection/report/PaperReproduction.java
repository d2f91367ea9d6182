package org.areaprotection.report;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.Version;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Job;
import org.areaprotection.experiment.Progress;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.experiment.ScenarioJobs;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;

/**
 * The project's main job: runs the paper's matrix, the two empty-map sweeps and the single
 * orthogonal-rooms instance, then writes into the output folder each experiment's {@code runs.csv},
 * the four tables beside the paper's numbers ({@code tables.md}), the figures ({@code figures/*.svg})
 * and an index page ({@code README.md}) that shows them and checks the paper's findings.
 */
public final class PaperReproduction {
    /** The experiments, by the scenario names the shipped files use. */
    public static final String MATRIX = "paper";
    public static final String SIDE_BY_SIDE = "empty-side-by-side";
    public static final String OPPOSITE = "empty-opposite";
    public static final String SINGLE = "single-orthogonal-rooms";
    public static final List<String> SCENARIOS = List.of(MATRIX, SIDE_BY_SIDE, OPPOSITE, SINGLE);
    /** The two-sided experiment's folder beside the paper's, summarised in README.md when present. */
    static final String ADVERSARIAL = "adversarial";
    /** The page with the wall time of the last run, beside README.md; ignored by git. */
    public static final String TIMINGS_PAGE = "timings.md";
    private static final List<String> STRATEGY_ORDER = List.of("random", "greedy", "strict-greedy", "bottleneck", "min-cut", "multi-stage");

    private PaperReproduction() {
    }

    /**
     * Runs everything and writes the results.
     *
     * @param scenarios the four scenarios, keyed by {@link #SCENARIOS} names
     * @param resume    keep finished rows of an interrupted earlier call
     * @return wall time in seconds
     */
    public static double run(Map<String, Scenario> scenarios, Path out, int threads, boolean resume, PrintStream log,
            boolean terminal) throws InterruptedException {
        return run(scenarios, out, threads, resume, log, terminal, Semantics.STANDARD);
    }

    /** As {@link #run(Map, Path, int, boolean, PrintStream, boolean)}, every run under {@code semantics}. */
    public static double run(Map<String, Scenario> scenarios, Path out, int threads, boolean resume, PrintStream log,
            boolean terminal, Semantics semantics) throws InterruptedException {
        Objects.requireNonNull(scenarios, "scenarios");
        for (String name : SCENARIOS) {
            if (!scenarios.containsKey(name)) {
                throw new InputException("missing scenario " + name);
            }
        }
        long t0 = System.nanoTime();
        List<Job> all = new ArrayList<>();
        for (String name : SCENARIOS) {
            all.addAll(ScenarioJobs.of(scenarios.get(name), List.of(), Params.empty()));
        }
        Progress progress = new Progress("paper", all.size(), log, terminal);
        List<ExperimentRunner.Part> parts = new ArrayList<>();
        for (String name : SCENARIOS) {
            Path dir = out.resolve(name);
            if (!resume) {
                for (String file : List.of(ExperimentRunner.RUNS_FILE, ExperimentRunner.TIMINGS_FILE, ExperimentRunner.BATCH_FILE)) {
                    Path p = dir.resolve(file);
                    try {
                        Files.deleteIfExists(p);
                    } catch (IOException e) {
                        throw new InputException(p + ": cannot replace (" + e.getMessage() + ")");
                    }
                }
            }
            parts.add(new ExperimentRunner.Part(ScenarioJobs.of(scenarios.get(name), List.of(), Params.empty()), dir,
                    ScenarioJobs.origin(scenarios.get(name))));
        }
        // one pool for the four experiments: no worker waits at the end of one for another's last run
        ExperimentRunner.runAll(parts, new ExperimentRunner.Options(threads, true, 1, 1, semantics), progress);
        progress.finish();
        double seconds = (System.nanoTime() - t0) / 1e9;
        writeReport(scenarios, out, seconds, threads, semantics);
        return seconds;
    }

    /** Writes tables, figures and the index page from the runs.csv files already in {@code out}. */
    public static void writeReport(Map<String, Scenario> scenarios, Path out, double seconds, int threads) {
        writeReport(scenarios, out, seconds, threads, Semantics.STANDARD);
    }

    /**
     * As {@link #writeReport(Map, Path, double, int)} for runs played under {@code semantics}; a NaN
     * {@code seconds} (a report rewritten without running) leaves the timings page as it is.
     */
    public static void writeReport(Map<String, Scenario> scenarios, Path out, double seconds, int threads, Semantics semantics) {
        List<ResultsCsv.Row> matrix = ResultsCsv.read(out.resolve(MATRIX).resolve(ExperimentRunner.RUNS_FILE));
        List<ResultsCsv.Row> side = ResultsCsv.read(out.resolve(SIDE_BY_SIDE).resolve(ExperimentRunner.RUNS_FILE));
        List<ResultsCsv.Row> opposite = ResultsCsv.read(out.resolve(OPPOSITE).resolve(ExperimentRunner.RUNS_FILE));
        List<ResultsCsv.Row> single = ResultsCsv.read(out.resolve(SINGLE).resolve(ExperimentRunner.RUNS_FILE));
        PaperTables paper = PaperTables.load();
        Map<String, CellStats> stats = CellStats.byCell(matrix);
        List<String> matrixStrategies = ordered(matrix);

        StringBuilder tables = new StringBuilder("# The paper's Tables 1-4 beside ours\n\n");
        tables.append("Mean ± standard deviation of attackers (of 100) that reached their targets within 150 steps over 10 seeds; ")
                .append("lower is better for the defenders; the best of each row in bold. `paper RND/GRD/SIM` are the paper's means.\n\n");
        for (String map : PaperGrid.MAPS) {
            tables.append("## ").append(Tables.title(map)).append("\n\n");
            tables.append(Tables.markdown(map, PaperGrid.PLACEMENTS, PaperGrid.RATIOS, matrixStrategies, stats, paper));
            tables.append('\n');
        }
        AtomicFile.writeText(out.resolve("tables.md"), tables.toString());

        Path fig = out.resolve("figures");
        AtomicFile.writeText(fig.resolve("empty-side-by-side.svg"), Figures.sweep(side, ordered(side),
                "Empty map, teams side by side", "distance the target area has moved (cells)"));
        AtomicFile.writeText(fig.resolve("empty-opposite.svg"), Figures.sweep(opposite, ordered(opposite),
                "Empty map, teams on opposite sides", "distance of each team from the central target area (cells)"));
        AtomicFile.writeText(fig.resolve("single-orthogonal-rooms.svg"), Figures.overTime(single, ordered(single),
                "One instance on orthogonal rooms (overlap)"));

        StringBuilder readme = new StringBuilder();
        boolean prototype = semantics == Semantics.PROTOTYPE;
        String up = prototype ? "../../" : "../"; // results/prototype/ is one level deeper
        readme.append(prototype ? "# Results under the prototype's semantics\n\n" : "# Results: the paper reproduced\n\n");
        if (prototype) {
            readme.append("Every run here played under `--semantics prototype`: the authors' 2017 prototype reproduced run for run ")
                    .append("(random, greedy and bottleneck are its RND, GRD and SIM; see [../crosscheck.md](../crosscheck.md)). ")
                    .append("The standard semantics' results, beside these, are in [../README.md](../README.md).\n\n");
        }
        readme.append("Software: area-protection ").append(Version.get()).append(" (`java -jar target/area-protection.jar --version`).\n\n");
        readme.append("Written by `java -jar target/area-protection.jar paper" + (prototype ? " --semantics prototype" : "")
                + "` (do not edit by hand: it is regenerated, ")
                .append("byte for byte the same on every machine). Wall times differ between runs, so they are kept out of the ")
                .append("committed files: each experiment's `timings.csv` and `timings.md` here, both ignored by git.\n\n");
        readme.append("Maps: our own drawings of *orthogonal rooms* and *ruins*, MovingAI *darkforest* drawn at 4.8:1 for *dark forest*, ")
                .append("and a window of MovingAI *mysticisles* as a **substitute** for *waterfront*, whose file could not be identified; ")
                .append("both windows chosen by `calibrate` ")
                .append("(see [maps/README.md](" + up + "maps/README.md)). Scenarios: [scenarios/](" + up + "scenarios/).\n\n");
        readme.append("| experiment | runs | file |\n|---|---:|---|\n");
        readme.append("| the paper's matrix (Tables 1-4) | ").append(matrix.size()).append(" | [paper/runs.csv](paper/runs.csv) |\n");
        readme.append("| empty map, teams side by side | ").append(side.size()).append(" | [empty-side-by-side/runs.csv](empty-side-by-side/runs.csv) |\n");
        readme.append("| empty map, teams opposite | ").append(opposite.size()).append(" | [empty-opposite/runs.csv](empty-opposite/runs.csv) |\n");
        readme.append("| one orthogonal-rooms instance | ").append(single.size()).append(" | [single-orthogonal-rooms/runs.csv](single-orthogonal-rooms/runs.csv) |\n\n");
        readme.append("## Figures\n\n");
        readme.append("![Empty map, teams side by side](figures/empty-side-by-side.svg)\n\n");
        readme.append("![Empty map, teams opposite](figures/empty-opposite.svg)\n\n");
        readme.append("![One instance on orthogonal rooms](figures/single-orthogonal-rooms.svg)\n\n");
        readme.append(tables.toString().replaceFirst("# The paper's Tables 1-4 beside ours", "## Tables 1-4 beside the paper's").replace("\n## ", "\n### "));
        readme.append(Findings.markdown(stats, side, opposite, paper, matrixStrategies));
        if (!prototype) {
            SemanticsComparison.markdown(out, stats, paper).ifPresent(section -> readme.append('\n').append(section));
            if (Files.isRegularFile(out.resolve("crosscheck.md"))) {
                readme.append("\n## Cross-check against the authors' prototype\n\n")
                        .append("Every run of the authors' own prototype in `scenarios/crosscheck/`, replayed under both semantics by ")
                        .append("`java -jar target/area-protection.jar crosscheck --out results/crosscheck.md`: see ")
                        .append("[crosscheck.md](crosscheck.md).\n\n").append(firstTable(out.resolve("crosscheck.md")));
            }
            Path adversarial = out.resolve(ADVERSARIAL).resolve(ExperimentRunner.RUNS_FILE);
            if (Files.isRegularFile(adversarial)) { // made by experiment scenarios/adversarial.scenario, then report
                readme.append('\n').append(Report.summary(ResultsCsv.read(adversarial), ADVERSARIAL));
            }
            if (Files.isRegularFile(out.resolve("calibration.md"))) {
                readme.append("\n## Calibrating the maps\n\n")
                        .append("Which map each of the paper's would have to be for our random and greedy to match its RND and GRD, ")
                        .append("and whether SIM then follows (`calibrate`, fitted under the prototype's semantics, tested on unseen ")
                        .append("seeds under both): see [calibration.md](calibration.md), which also re-checks the paper's findings on ")
                        .append("the chosen maps and says which were replaced. Its first table, on the test seeds:\n\n")
                        .append(firstTable(out.resolve("calibration.md")));
            }
        }
        AtomicFile.writeText(out.resolve("README.md"), readme.toString());
        if (Double.isNaN(seconds)) {
            return;
        }
        AtomicFile.writeText(out.resolve(TIMINGS_PAGE), String.format(Locale.ROOT,
                "# Wall time of the last paper run%n%nThe last run took %.1f s of wall time with %d worker threads on a machine "
                        + "with %d cores (%s, Java %s). Per-run times: each experiment's timings.csv.%n",
                seconds, threads, Runtime.getRuntime().availableProcessors(), System.getProperty("os.arch"), System.getProperty("java.version")));
    }

    /** The first table of a report (a crosscheck's summary, a calibration's per-map gaps), or nothing. */
    private static String firstTable(Path report) {
        try {
            StringBuilder sb = new StringBuilder();
            boolean inTable = false;
            for (String line : Files.readAllLines(report, java.nio.charset.StandardCharsets.UTF_8)) {
                if (line.startsWith("|")) {
                    inTable = true;
                    sb.append(line).append('\n');
                } else if (inTable) {
                    break;
                }
            }
            return sb.toString();
        } catch (IOException e) {
            throw new InputException(report + ": cannot read (" + e.getMessage() + ")");
        }
    }

    /** Strategies present in the rows, in the project's usual column order. */
    static List<String> ordered(List<ResultsCsv.Row> rows) {
        Set<String> present = new LinkedHashSet<>();
        for (ResultsCsv.Row r : rows) {
            present.add(r.strategy());
        }
        List<String> out = new ArrayList<>();
        for (String s : STRATEGY_ORDER) {
            if (present.remove(s)) {
                out.add(s);
            }
        }
        out.addAll(present);
        return out;
    }
}
