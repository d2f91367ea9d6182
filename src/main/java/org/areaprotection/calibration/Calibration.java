package org.areaprotection.calibration;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.function.BiFunction;
import org.areaprotection.Digest;
import org.areaprotection.InputException;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Job;
import org.areaprotection.experiment.Progress;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;
import org.areaprotection.strategy.Strategies;

/**
 * Calibrating one map of a scenario: which candidate map, played on the scenario's cells of that map with
 * its rectangles, comes closest to the target numbers on the fitting columns.
 *
 * <p>Three stages, each a batch of {@link ExperimentRunner} (parallel, resumable, the same for any number
 * of threads): <b>coarse</b> ({@code OUT/coarse}) plays every candidate on the first {@code coarse} fitting
 * seeds; <b>fine</b> ({@code OUT/fine}) plays the {@code keep} best of them on the other fitting seeds, and
 * the choice is the lowest gap over all fitting seeds; <b>test</b> ({@code OUT/test-SEMANTICS}) plays the
 * chosen candidate and the scenario's own map ({@code current}) on the test seeds, never used to choose,
 * with the fitting and the held-out columns, under the fitting semantics and the other one.
 *
 * <p>The gap of a candidate is the root mean square, over the (cell, column) pairs with a target, of its
 * mean arrivals minus the target. Ties go to the candidate listed first. Candidates whose rectangles
 * cannot hold their agents are dropped before any run and named in the result. The result is a pure
 * function of (scenario, map, candidates, target, columns, seeds, keep, semantics).
 */
public final class Calibration {
    /** The label of the scenario's own map among the candidates. */
    public static final String CURRENT = "current";

    /**
     * What to calibrate.
     *
     * @param fit     the target columns fitted (e.g. RND, GRD)
     * @param heldOut the target columns reported on the test seeds only (e.g. SIM)
     * @param fitSeeds fitting seeds; the first {@code coarse} of them play in the coarse stage
     * @param keep    how many of the coarse stage's best go on to the fine stage
     */
    public record Config(Scenario scenario, String mapName, List<Candidate> candidates, TargetTable target, List<String> fit,
            List<String> heldOut, long[] fitSeeds, int coarse, long[] testSeeds, int keep, Semantics semantics) {
        public Config {
            Objects.requireNonNull(scenario, "scenario");
            Objects.requireNonNull(mapName, "mapName");
            candidates = List.copyOf(candidates);
            fit = List.copyOf(fit);
            heldOut = List.copyOf(heldOut);
            fitSeeds = fitSeeds.clone();
            testSeeds = testSeeds.clone();
            Objects.requireNonNull(semantics, "semantics");
        }
    }

    /** A candidate's gap on the fitting columns: after the coarse stage, and on all fitting seeds if it went on. */
    public record Ranked(Candidate candidate, double coarseGap, double fineGap) {
    }

    /** A candidate on the test seeds under one semantics: its gaps and its mean per (cell, column). */
    public record Tested(Candidate candidate, Semantics semantics, double fitGap, double heldOutGap, Map<String, Double> means) {
    }

    /** The outcome: ranking (best first), the dropped candidates with why, the chosen one, the tests. */
    public record Result(Config config, List<Ranked> ranking, Map<String, String> dropped, Candidate chosen, List<Tested> tests,
            int ran) {
    }

    private Calibration() {
    }

    /**
     * Runs the three stages into {@code outDir}.
     *
     * @throws InputException for an unknown map, no target for the fitting columns on that map, an empty
     *                        family, a family in which no candidate holds the agents, or results in the way
     */
    public static Result run(Config c, Path outDir, ExperimentRunner.Options options, BiFunction<String, Integer, Progress> progress)
            throws InterruptedException {
        List<Cell> cells = cells(c);
        if (c.candidates().isEmpty()) {
            throw new InputException("the family of candidate maps is empty");
        }
        Candidate current = new Candidate(CURRENT, c.scenario().map(c.mapName()), "the scenario's map " + c.scenario().mapFile(c.mapName()));
        List<Candidate> all = new ArrayList<>();
        all.add(current);
        Set<String> labels = new LinkedHashSet<>(List.of(CURRENT));
        for (Candidate k : c.candidates()) {
            if (!labels.add(k.label())) {
                throw new InputException("two candidates are labelled " + k.label());
            }
            all.add(k);
        }
        Map<String, String> dropped = new LinkedHashMap<>();
        List<Candidate> feasible = new ArrayList<>();
        for (Candidate k : all) {
            String why = problem(k, cells, c.fitSeeds()[0]);
            if (why == null) {
                feasible.add(k);
            } else {
                dropped.put(k.label(), why);
            }
        }
        if (feasible.size() < 2) {
            throw new InputException("no candidate of the family can hold the agents of " + c.mapName() + "'s rectangles (e.g. "
                    + dropped.entrySet().stream().filter(e -> !e.getKey().equals(CURRENT)).map(Map.Entry::getValue).findFirst().orElse("?") + ")");
        }
        List<String> fitStrategies = c.fit().stream().map(TargetTable::strategyOf).toList();
        Map<String, String> origin = origin(c, all);
        long[] coarseSeeds = java.util.Arrays.copyOf(c.fitSeeds(), c.coarse());
        long[] fineSeeds = java.util.Arrays.copyOfRange(c.fitSeeds(), c.coarse(), c.fitSeeds().length);
        ExperimentRunner.Options fitOptions = withSemantics(options, c.semantics());
        int ran = 0;

        List<Job> coarseJobs = jobs(c, feasible, cells, fitStrategies, coarseSeeds);
        ran += ExperimentRunner.run(coarseJobs, outDir.resolve("coarse"), fitOptions, progress.apply("coarse", coarseJobs.size()), origin).ran();
        Map<String, double[]> coarseMeans = means(ResultsCsv.read(outDir.resolve("coarse").resolve(ExperimentRunner.RUNS_FILE)));
        List<Ranked> ranking = new ArrayList<>();
        for (Candidate k : feasible) {
            ranking.add(new Ranked(k, gap(c, cells, k.label(), c.fit(), coarseMeans, null), Double.NaN));
        }
        ranking.sort(Comparator.comparingDouble(Ranked::coarseGap)); // stable: ties keep family order
        List<Candidate> refined = new ArrayList<>();
        for (int i = 0; i < Math.min(c.keep(), ranking.size()); i++) {
            refined.add(ranking.get(i).candidate());
        }
        if (!refined.contains(current)) {
            refined.add(current); // its fit on all seeds is part of the before/after
        }
        Map<String, double[]> fitMeans = coarseMeans;
        if (fineSeeds.length > 0) {
            List<Job> fineJobs = jobs(c, refined, cells, fitStrategies, fineSeeds);
            ran += ExperimentRunner.run(fineJobs, outDir.resolve("fine"), fitOptions, progress.apply("fine", fineJobs.size()), origin).ran();
            List<ResultsCsv.Row> rows = new ArrayList<>(ResultsCsv.read(outDir.resolve("coarse").resolve(ExperimentRunner.RUNS_FILE)));
            rows.addAll(ResultsCsv.read(outDir.resolve("fine").resolve(ExperimentRunner.RUNS_FILE)));
            fitMeans = means(rows);
        }
        for (int i = 0; i < ranking.size(); i++) {
            Ranked r = ranking.get(i);
            if (refined.contains(r.candidate())) {
                ranking.set(i, new Ranked(r.candidate(), r.coarseGap(), gap(c, cells, r.candidate().label(), c.fit(), fitMeans, null)));
            }
        }
        Candidate chosen = refined.get(0);
        double best = Double.POSITIVE_INFINITY;
        for (Ranked r : ranking) { // ranking order, so ties go to the better coarse gap, then family order
            if (!Double.isNaN(r.fineGap()) && r.fineGap() < best) {
                best = r.fineGap();
                chosen = r.candidate();
            }
        }

        List<Candidate> tested = chosen == current ? List.of(current) : List.of(chosen, current);
        List<String> testColumns = new ArrayList<>(c.fit());
        testColumns.addAll(c.heldOut());
        List<String> testStrategies = testColumns.stream().map(TargetTable::strategyOf).toList();
        List<Tested> tests = new ArrayList<>();
        Semantics other = c.semantics() == Semantics.PROTOTYPE ? Semantics.STANDARD : Semantics.PROTOTYPE;
        for (Semantics s : List.of(c.semantics(), other)) {
            Path dir = outDir.resolve("test-" + s.key());
            List<Job> testJobs = jobs(c, tested, cells, testStrategies, c.testSeeds());
            ran += ExperimentRunner.run(testJobs, dir, withSemantics(options, s), progress.apply("test " + s.key(), testJobs.size()), origin).ran();
            Map<String, double[]> m = means(ResultsCsv.read(dir.resolve(ExperimentRunner.RUNS_FILE)));
            for (Candidate k : tested) {
                Map<String, Double> cellMeans = new LinkedHashMap<>();
                gap(c, cells, k.label(), testColumns, m, cellMeans);
                tests.add(new Tested(k, s, gap(c, cells, k.label(), c.fit(), m, null),
                        c.heldOut().isEmpty() ? Double.NaN : gap(c, cells, k.label(), c.heldOut(), m, null), cellMeans));
            }
        }
        return new Result(c, ranking, dropped, chosen, tests, ran);
    }

    /** The scenario's cells of the map; at least one with a target on a fitting column. */
    static List<Cell> cells(Config c) {
        if (!c.scenario().mapNames().contains(c.mapName())) {
            throw new InputException("--map " + c.mapName() + ": not a map of scenario " + c.scenario().name() + " (maps "
                    + String.join(" ", c.scenario().mapNames()) + ")");
        }
        if (c.fit().isEmpty()) {
            throw new InputException("--fit: no column to fit");
        }
        for (String col : concat(c.fit(), c.heldOut())) {
            if (!c.target().columns().contains(col)) {
                throw new InputException(c.target().source() + ": no column " + col + " (columns " + String.join(", ", c.target().columns()) + ")");
            }
            String s = TargetTable.strategyOf(col);
            if (!Strategies.names().contains(s)) {
                throw new InputException(c.target().source() + ": column " + col + " names no strategy (known: RND, GRD, SIM or "
                        + String.join(", ", Strategies.names()) + ")");
            }
        }
        List<Cell> cells = new ArrayList<>();
        for (Cell cell : c.scenario().cells()) {
            if (cell.mapName().equals(c.mapName()) && c.fit().stream().anyMatch(col -> target(c, cell, col) != null)) {
                cells.add(cell);
            }
        }
        if (cells.isEmpty()) {
            throw new InputException(c.target().source() + ": no " + String.join("/", c.fit()) + " target for any cell of " + c.mapName());
        }
        return cells;
    }

    private static List<String> concat(List<String> a, List<String> b) {
        List<String> out = new ArrayList<>(a);
        out.addAll(b);
        return out;
    }

    private static Double target(Config c, Cell cell, String column) {
        return c.target().value(c.mapName(), cell.placementLabel(), cell.ratio().toString(), column).orElse(null);
    }

    /** Why a candidate cannot play the cells (size, rectangles that cannot hold their agents), or null. */
    private static String problem(Candidate k, List<Cell> cells, long seed) {
        for (Cell cell : cells) {
            try {
                on(k, cell).instance(seed);
            } catch (InputException e) {
                return e.getMessage();
            }
        }
        return null;
    }

    /**
     * The cell with the candidate's map in place of the scenario's, under the candidate's label, and with the
     * candidate's rectangles where it brings some for the cell's placement.
     */
    static Cell on(Candidate k, Cell cell) {
        return new Cell(k.label(), k.map(), cell.placement(), cell.distance(), cell.ratio(), cell.attackers(), cell.defenders(),
                cell.steps(), k.areas().getOrDefault(cell.placement(), cell.areas()), cell.origin());
    }

    private static List<Job> jobs(Config c, List<Candidate> candidates, List<Cell> cells, List<String> strategies, long[] seeds) {
        List<Job> jobs = new ArrayList<>();
        for (Candidate k : candidates) {
            for (Cell base : cells) {
                Cell cell = on(k, base);
                for (long seed : seeds) {
                    for (String s : strategies) {
                        jobs.add(new Job(k.label(), cell.placementLabel(), cell.ratio().toString(), cell.attackers(), cell.defenders(), s,
                                seed, cell.steps(), c.scenario().params(), cell::instance));
                    }
                }
            }
        }
        return jobs;
    }

    /** The batch record's origin: scenario, map and every candidate's cells, so a resume cannot mix families. */
    private static Map<String, String> origin(Config c, List<Candidate> all) {
        Digest d = new Digest();
        for (Candidate k : all) {
            d.add(k.label() + " " + k.map().width() + "x" + k.map().height() + "\n").add(k.map().passability());
            k.areas().entrySet().stream().sorted(Map.Entry.comparingByKey()) // a candidate's own rectangles are part of it
                    .forEach(e -> d.add(e.getKey() + " " + e.getValue() + "\n"));
        }
        return Map.of("scenario", c.scenario().name() + " " + c.scenario().digest(), "calibrate", c.mapName() + " " + d.text());
    }

    private static ExperimentRunner.Options withSemantics(ExperimentRunner.Options o, Semantics s) {
        return new ExperimentRunner.Options(o.threads(), o.resume(), 1, 1, s);
    }

    /** Sum and count of arrivals per {@code map|placement|ratio|strategy}. */
    static Map<String, double[]> means(List<ResultsCsv.Row> rows) {
        Map<String, double[]> m = new HashMap<>();
        for (ResultsCsv.Row r : rows) {
            String key = r.get(org.areaprotection.experiment.Column.MAP) + "|" + r.get(org.areaprotection.experiment.Column.PLACEMENT)
                    + "|" + r.get(org.areaprotection.experiment.Column.RATIO) + "|" + r.strategy();
            double[] sc = m.computeIfAbsent(key, k -> new double[2]);
            sc[0] += r.arrived();
            sc[1]++;
        }
        return m;
    }

    /**
     * The root-mean-square gap of a candidate on the columns over the cells with a target; when
     * {@code cellMeans} is given, fills it with {@code placement ratio column -> mean}.
     */
    static double gap(Config c, List<Cell> cells, String label, List<String> columns, Map<String, double[]> means,
            Map<String, Double> cellMeans) {
        double sq = 0;
        int n = 0;
        for (Cell cell : cells) {
            for (String col : columns) {
                double[] sc = means.get(label + "|" + cell.placementLabel() + "|" + cell.ratio() + "|" + TargetTable.strategyOf(col));
                if (sc == null || sc[1] == 0) {
                    continue;
                }
                double mean = sc[0] / sc[1];
                if (cellMeans != null) {
                    cellMeans.put(cell.placementLabel() + " " + cell.ratio() + " " + col, mean);
                }
                Double t = target(c, cell, col);
                if (t != null) {
                    sq += (mean - t) * (mean - t);
                    n++;
                }
            }
        }
        return n == 0 ? Double.NaN : Math.sqrt(sq / n);
    }
}
