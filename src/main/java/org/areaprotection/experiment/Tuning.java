package org.areaprotection.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.BiFunction;
import java.util.regex.Pattern;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.move.MoverParameters;
import org.areaprotection.strategy.Strategies;

/**
 * Tuning a strategy's parameters: play every setting of a grid on the cells of a scenario for a set of
 * training seeds, choose the setting with the lowest mean arrivals, then play the chosen setting and the
 * default one on other (test) seeds, so one sees whether what was learnt on the training seeds holds on
 * seeds it has not seen.
 *
 * <p>The candidates are, in this order, the <em>default setting</em> (the scenario's parameters as they
 * are: what {@code experiment} would play) and then every combination of the grid's values, the first
 * axis outermost and the last varying fastest. Each setting's runs carry its label in the CSV's
 * {@code strategy} column ({@link Job#label()}): {@code bottleneck} for the default,
 * {@code bottleneck[radius=4 borderBlocked=false]} for a grid point (keys of the strategy without its
 * prefix, other keys in full). All training runs go to one {@code runs.csv} under {@code OUT/train}, the
 * test runs to {@code OUT/test}, through {@link ExperimentRunner}: parallel, resumable, and the same for
 * any number of threads.
 *
 * <p>Guarantees: every candidate plays the same jobs (cells x training seeds), so means compare like
 * with like; the choice is the lowest mean, ties to the candidate listed first (the default, then grid
 * order), decided on exact integer sums; results are read back from the CSV and only rows of the current
 * jobs count, so a resumed folder holding rows of an older grid does not change the outcome; the whole
 * result is a pure function of (scenario, strategy, grid, seeds) apart from the timing figures and the
 * counts of runs played now and before.
 */
public final class Tuning {
    /** Folder under the output folder for the training runs. */
    public static final String TRAIN_DIR = "train";
    /** Folder under the output folder for the test runs. */
    public static final String TEST_DIR = "test";
    /** Most settings one grid may expand to. */
    public static final int MAX_SETTINGS = 1000;
    private static final Pattern VALUE = Pattern.compile("[A-Za-z0-9._+-]+");

    /** One parameter of the grid and the values it takes, in the order tried. */
    public record Axis(String key, List<String> values) {
        public Axis {
            Objects.requireNonNull(key, "key");
            values = List.copyOf(values);
            if (values.isEmpty()) {
                throw new IllegalArgumentException("axis " + key + " has no values");
            }
        }
    }

    /**
     * A candidate setting.
     *
     * @param label  the CSV's strategy column for its runs
     * @param values the grid's values (key to value, grid order); empty for the default setting
     * @param params the parameters its runs are played with: the scenario's, with {@code values} on top
     */
    public record Setting(String label, Map<String, String> values, Params params) {
        public Setting {
            Objects.requireNonNull(label, "label");
            values = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(values));
            Objects.requireNonNull(params, "params");
        }

        public boolean isDefault() {
            return values.isEmpty();
        }
    }

    /**
     * What a tuning plays.
     *
     * @param strategy the registry name of the strategy tuned
     * @param grid     the axes; see {@link #checkGrid}
     * @param train    training seeds, non-empty, distinct
     * @param test     test seeds, non-empty, distinct, none among the training seeds
     */
    public record Config(Scenario scenario, String strategy, List<Axis> grid, long[] train, long[] test) {
        public Config {
            Objects.requireNonNull(scenario, "scenario");
            Objects.requireNonNull(strategy, "strategy");
            grid = List.copyOf(grid);
            train = train.clone();
            test = test.clone();
        }
    }

    /** A setting's results on a set of runs: how many, the sum of arrivals, the mean allocation time. */
    public record Score(Setting setting, int runs, long arrived, double allocationMs) {
        public double mean() {
            return runs == 0 ? Double.NaN : (double) arrived / runs;
        }
    }

    /**
     * Chosen against default run by run on the same (cell, seed): in how many runs the chosen setting let
     * fewer attackers arrive, more, or as many, and the statistics of the difference chosen - default per
     * run (its mean equals the difference of the means).
     */
    public record Paired(int better, int worse, int equal, CellStats difference) {
    }

    /**
     * The outcome of a tuning.
     *
     * @param training every candidate's training score, in candidate order
     * @param chosen   the candidate with the lowest training mean (ties to the one listed first)
     * @param testDefault  the default setting on the test seeds
     * @param testChosen   the chosen setting on the test seeds (the same object as {@code testDefault} when
     *                     the default was chosen)
     * @param testCells    per cell ({@link CellStats#cellKey} with the label as strategy) the test statistics
     * @param trainPaired  chosen against default on the training runs; {@code testPaired} on the test runs
     * @param trainRuns    training jobs run now / already in the CSV; {@code testRuns} likewise
     */
    public record Result(Config config, List<Setting> settings, List<Score> training, Setting chosen, Score testDefault,
            Score testChosen, Map<String, CellStats> testCells, Paired trainPaired, Paired testPaired,
            ExperimentRunner.Summary trainRuns, ExperimentRunner.Summary testRuns) {
    }

    private Tuning() {
    }

    /**
     * The grid used when none is given: for {@code bottleneck}, {@code bottleneck.radius=4,8,15,25} x
     * {@code bottleneck.borderBlocked=true,false} x {@code bottleneck.stopAtFirstMiss=false,true} (16
     * settings, the registry defaults among them).
     *
     * @throws InputException for a strategy without a default grid
     */
    public static List<Axis> defaultGrid(String strategy) {
        if (strategy.equals("bottleneck")) {
            return List.of(new Axis("bottleneck.radius", List.of("4", "8", "15", "25")),
                    new Axis("bottleneck.borderBlocked", List.of("true", "false")),
                    new Axis("bottleneck.stopAtFirstMiss", List.of("false", "true")));
        }
        throw new InputException("no default grid for strategy " + strategy + ": give --grid KEY=V1,V2,... (keys: "
                + String.join(", ", tunableKeys(strategy)) + ")");
    }

    /**
     * The keys a grid may vary for a strategy: its own parameters and the simulation's ({@code move.*}).
     *
     * @throws InputException for an unknown strategy
     */
    public static Set<String> tunableKeys(String strategy) {
        Strategies.Entry e = Strategies.entries().get(strategy);
        if (e == null) {
            throw new InputException("unknown strategy '" + strategy + "' (known: " + String.join(", ", Strategies.names()) + ")");
        }
        Set<String> keys = new TreeSet<>();
        for (org.areaprotection.Parameter p : e.parameters()) {
            keys.add(p.key());
        }
        for (org.areaprotection.Parameter p : MoverParameters.ALL) {
            keys.add(p.key());
        }
        return keys;
    }

    /**
     * Checks a grid: known keys, each once; values non-empty, of letters, digits and {@code . _ + -}
     * only (they go into labels and folder-free CSV fields), each once per axis; at most
     * {@link #MAX_SETTINGS} combinations.
     *
     * @throws InputException naming the first problem
     */
    public static void checkGrid(String strategy, List<Axis> grid) {
        Set<String> known = tunableKeys(strategy);
        if (grid.isEmpty()) {
            throw new InputException("the grid is empty");
        }
        Set<String> seen = new HashSet<>();
        long combinations = 1;
        for (Axis a : grid) {
            if (!known.contains(a.key())) {
                throw new InputException("grid key " + a.key() + " is not a parameter of " + strategy + " (known: "
                        + String.join(", ", known) + ")");
            }
            if (!seen.add(a.key())) {
                throw new InputException("grid key " + a.key() + " given twice");
            }
            Set<String> values = new HashSet<>();
            for (String v : a.values()) {
                if (!VALUE.matcher(v).matches()) {
                    throw new InputException("grid " + a.key() + ": value '" + v + "' is empty or has characters other than letters, digits, . _ + -");
                }
                if (!values.add(v)) {
                    throw new InputException("grid " + a.key() + ": value " + v + " listed twice");
                }
            }
            combinations *= a.values().size();
            if (combinations > MAX_SETTINGS) {
                throw new InputException("the grid has more than " + MAX_SETTINGS + " combinations");
            }
        }
    }

    /**
     * The candidates: the default setting, then every grid point in grid order. Each setting's
     * parameters are checked by creating the strategy, so a bad value fails here, before any run.
     *
     * @throws InputException for a bad grid or a value the strategy rejects
     */
    public static List<Setting> settings(String strategy, Params base, List<Axis> grid) {
        checkGrid(strategy, grid);
        List<Setting> out = new ArrayList<>();
        out.add(new Setting(strategy, Map.of(), base));
        int[] index = new int[grid.size()];
        while (true) {
            Map<String, String> values = new LinkedHashMap<>();
            Params p = base;
            StringBuilder label = new StringBuilder(strategy).append('[');
            for (int i = 0; i < grid.size(); i++) {
                Axis a = grid.get(i);
                String v = a.values().get(index[i]);
                values.put(a.key(), v);
                p = p.with(a.key(), v);
                if (i > 0) {
                    label.append(' ');
                }
                String shortKey = a.key().startsWith(strategy + ".") ? a.key().substring(strategy.length() + 1) : a.key();
                label.append(shortKey).append('=').append(v);
            }
            out.add(new Setting(label.append(']').toString(), values, p));
            int i = grid.size() - 1;
            while (i >= 0 && ++index[i] == grid.get(i).values().size()) {
                index[i] = 0;
                i--;
            }
            if (i < 0) {
                break;
            }
        }
        for (Setting s : out) {
            Strategies.create(strategy, s.params());
        }
        return out;
    }

    /** The jobs of some settings on every cell of the scenario for the given seeds: cell x seed x setting. */
    public static List<Job> jobs(Scenario scenario, String strategy, List<Setting> settings, long[] seeds) {
        List<Job> jobs = new ArrayList<>();
        for (Cell cell : scenario.cells()) {
            for (long seed : seeds) {
                for (Setting s : settings) {
                    jobs.add(new Job(cell.mapName(), cell.placementLabel(), cell.ratio().toString(), cell.attackers(),
                            cell.defenders(), strategy, seed, cell.steps(), s.params(), cell::instance, s.label()));
                }
            }
        }
        return jobs;
    }

    /** Checks the seed lists: non-empty, distinct, disjoint. */
    static void checkSeeds(long[] train, long[] test) {
        if (train.length == 0) {
            throw new InputException("no training seeds");
        }
        if (test.length == 0) {
            throw new InputException("no test seeds");
        }
        Set<Long> t = new HashSet<>();
        for (long s : train) {
            if (!t.add(s)) {
                throw new InputException("training seed " + s + " listed twice");
            }
        }
        Set<Long> u = new HashSet<>();
        List<Long> shared = new ArrayList<>();
        for (long s : test) {
            if (!u.add(s)) {
                throw new InputException("test seed " + s + " listed twice");
            }
            if (t.contains(s)) {
                shared.add(s);
            }
        }
        if (!shared.isEmpty()) {
            throw new InputException("training and test seeds overlap: " + shared.stream().map(String::valueOf)
                    .reduce((a, b) -> a + ", " + b).orElse(""));
        }
    }

    /**
     * Plays the tuning into {@code outDir}: training runs into {@code outDir/train}, test runs into
     * {@code outDir/test}. Writes no report (the {@code tune} command writes one).
     *
     * @param options  threads and resume (shards are not supported: must be 1/1)
     * @param progress makes the progress display of a phase from its label and number of jobs; may be null
     * @throws InputException for a bad configuration (before any run), or an output folder that holds a
     *                        results file while {@code resume} is off
     */
    public static Result run(Config config, Path outDir, ExperimentRunner.Options options,
            BiFunction<String, Integer, Progress> progress) throws InterruptedException {
        Objects.requireNonNull(config, "config");
        Objects.requireNonNull(outDir, "outDir");
        if (options.shardCount() != 1) {
            throw new IllegalArgumentException("tuning does not run in shards");
        }
        checkSeeds(config.train(), config.test());
        List<Setting> settings = settings(config.strategy(), config.scenario().params(), config.grid());

        List<Job> trainJobs = jobs(config.scenario(), config.strategy(), settings, config.train());
        ExperimentRunner.Summary trainSummary = ExperimentRunner.runGrowing(trainJobs, outDir.resolve(TRAIN_DIR), options,
                progress == null ? null : progress.apply("tune train", trainJobs.size()), origin(config));
        List<ResultsCsv.Row> trainRows = TuningScores.rowsOf(trainJobs, trainSummary.file());
        List<Score> training = new ArrayList<>();
        for (Setting s : settings) {
            training.add(TuningScores.score(s, trainRows));
        }
        Setting chosen = TuningScores.best(training).setting();
        Setting byDefault = settings.get(0);

        List<Setting> testSettings = chosen.isDefault() ? List.of(byDefault) : List.of(byDefault, chosen);
        List<Job> testJobs = jobs(config.scenario(), config.strategy(), testSettings, config.test());
        ExperimentRunner.Summary testSummary = ExperimentRunner.runGrowing(testJobs, outDir.resolve(TEST_DIR), options,
                progress == null ? null : progress.apply("tune test", testJobs.size()), origin(config));
        List<ResultsCsv.Row> testRows = TuningScores.rowsOf(testJobs, testSummary.file());
        Score testDefault = TuningScores.score(byDefault, testRows);
        Score testChosen = chosen.isDefault() ? testDefault : TuningScores.score(chosen, testRows);
        return new Result(config, settings, training, chosen, testDefault, testChosen, CellStats.byCell(testRows),
                TuningScores.paired(trainRows, chosen, byDefault), TuningScores.paired(testRows, chosen, byDefault),
                trainSummary, testSummary);
    }

    /** What a tuning's batch comes from: the scenario and the parameters its settings start from. */
    private static Map<String, String> origin(Config config) {
        Map<String, String> o = new LinkedHashMap<>(ScenarioJobs.origin(config.scenario()));
        o.put("tuning", config.strategy() + " from " + config.scenario().params());
        return o;
    }
}
