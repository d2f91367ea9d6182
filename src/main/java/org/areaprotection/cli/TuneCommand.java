package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Progress;
import org.areaprotection.experiment.Tuning;
import org.areaprotection.report.TuningReport;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;

/** {@code tune SCENARIO --out DIR}: sweep a strategy's parameters on training seeds, check the best on test seeds. */
final class TuneCommand implements Command {
    /** Most seeds one --train or --test may list. */
    private static final int MAX_SEEDS = 10_000;

    @Override
    public String name() {
        return "tune";
    }

    @Override
    public String summary() {
        return "sweep a strategy's parameters on training seeds, evaluate the best on test seeds";
    }

    @Override
    public String help() {
        return """
                usage: tune SCENARIO --out DIR [--strategy bottleneck] [--grid KEY=V1,V2,...]... [--train 1..5]
                            [--test 6..10] [--threads N] [--resume]

                Plays the default setting (the scenario's parameters) and every combination of the grid's values
                on every cell of the scenario for the training seeds (DIR/train/runs.csv), chooses the setting
                with the lowest mean arrivals over all those runs (ties: the default, then grid order), then
                plays the chosen and the default setting on the test seeds (DIR/test/runs.csv) and writes the
                report DIR/tune.md. The scenario's seeds and strategies lines are not used.

                  --out DIR          output folder (required); existing results need --resume
                  --strategy NAME    the strategy to tune (default bottleneck)
                  --grid KEY=V1,V2   one axis of the grid (repeatable): a parameter of the strategy or move.*;
                                     default for bottleneck: bottleneck.radius=4,8,15,25
                                     bottleneck.borderBlocked=true,false bottleneck.stopAtFirstMiss=false,true
                  --train SEEDS      training seeds, e.g. 1..5 or 1,3,5 or 1..3,9 (default 1..5)
                  --test SEEDS       test seeds, disjoint from the training seeds (default 6..10)
                  --threads N        worker threads (default: all cores)
                  --resume           keep finished runs in DIR and play only what is missing
                """ + SemanticsFlag.HELP;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws Exception {
        Args args = new Args("tune").option("--out").option("--strategy").option("--grid").option("--train").option("--test")
                .option("--threads").flag("--resume").option(SemanticsFlag.FLAG).parse(argList);
        if (args.positional().size() != 1) {
            throw new InputException("tune needs exactly one scenario file (see: tune --help)");
        }
        String strategy = args.get("--strategy", "bottleneck");
        Tuning.tunableKeys(strategy); // an unknown strategy fails before the scenario is read
        List<Tuning.Axis> grid = args.has("--grid") ? grid(args.all("--grid")) : Tuning.defaultGrid(strategy);
        Tuning.checkGrid(strategy, grid);
        long[] train = seeds(args.get("--train", "1..5"), "--train");
        long[] test = seeds(args.get("--test", "6..10"), "--test");
        checkSeedFlags(train, test);
        int threads = args.getInt("--threads", Runtime.getRuntime().availableProcessors(), 1);
        Path outDir = Path.of(args.require("--out"));
        Scenario scenario = Scenario.load(Path.of(args.positional().get(0)));
        Semantics semantics = SemanticsFlag.of(args, scenario.semantics());
        for (Tuning.Axis axis : grid) {
            for (String value : axis.values()) {
                SemanticsFlag.check(semantics, List.of(strategy), scenario.params().with(axis.key(), value));
            }
        }
        SemanticsFlag.check(semantics, List.of(strategy), scenario.params());

        long t0 = System.nanoTime();
        boolean terminal = Progress.stderrIsTerminal();
        Tuning.Result r = Tuning.run(new Tuning.Config(scenario, strategy, grid, train, test), outDir,
                new ExperimentRunner.Options(threads, args.has("--resume"), 1, 1, semantics),
                (label, total) -> new Progress(label, total, err, terminal));
        Path report = outDir.resolve(TuningReport.FILE);
        AtomicFile.writeText(report, TuningReport.markdown(r));
        out.print(TuningReport.summary(r));
        out.printf(Locale.ROOT, "%d runs played in %.1f s; report %s%n", r.trainRuns().ran() + r.testRuns().ran(),
                (System.nanoTime() - t0) / 1e9, report);
        return 0;
    }

    /** {@code KEY=V1,V2,...} per flag. */
    static List<Tuning.Axis> grid(List<String> specs) {
        List<Tuning.Axis> axes = new ArrayList<>();
        for (String spec : specs) {
            int eq = spec.indexOf('=');
            if (eq <= 0 || eq == spec.length() - 1) {
                throw new InputException("--grid " + spec + ": expected KEY=V1,V2,..., e.g. bottleneck.radius=4,8,15");
            }
            List<String> values = Arrays.stream(spec.substring(eq + 1).split(",", -1)).map(String::trim).toList();
            if (values.contains("")) {
                throw new InputException("--grid " + spec + ": empty value in the list");
            }
            axes.add(new Tuning.Axis(spec.substring(0, eq).trim(), values));
        }
        return axes;
    }

    /** Seeds as {@code 1..5}, {@code 1,3,5} or a mix such as {@code 1..3,9}; distinct. */
    static long[] seeds(String text, String flag) {
        List<Long> out = new ArrayList<>();
        java.util.Set<Long> seen = new java.util.HashSet<>();
        for (String item : text.split(",", -1)) {
            String s = item.trim();
            int dots = s.indexOf("..");
            long from;
            long to;
            try {
                from = Long.parseLong(dots < 0 ? s : s.substring(0, dots).trim());
                to = dots < 0 ? from : Long.parseLong(s.substring(dots + 2).trim());
            } catch (NumberFormatException e) {
                throw new InputException(flag + " " + text + ": expected seeds such as 1..5 or 1,3,5");
            }
            if (to < from) {
                throw new InputException(flag + " " + text + ": range " + s + " is empty");
            }
            if (to - from >= MAX_SEEDS || out.size() + (to - from + 1) > MAX_SEEDS) {
                throw new InputException(flag + " " + text + ": more than " + MAX_SEEDS + " seeds");
            }
            for (long v = from; v <= to; v++) {
                if (!seen.add(v)) {
                    throw new InputException(flag + " " + text + ": seed " + v + " listed twice");
                }
                out.add(v);
            }
        }
        return out.stream().mapToLong(Long::longValue).toArray();
    }

    private static void checkSeedFlags(long[] train, long[] test) {
        List<Long> shared = new ArrayList<>();
        for (long a : test) {
            for (long b : train) {
                if (a == b) {
                    shared.add(a);
                }
            }
        }
        if (!shared.isEmpty()) {
            throw new InputException("--train and --test overlap in seed" + (shared.size() > 1 ? "s " : " ")
                    + String.join(", ", shared.stream().map(String::valueOf).toList()) + ": test seeds must be unseen in training");
        }
    }
}
