package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.Echo;
import org.areaprotection.InputException;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Job;
import org.areaprotection.experiment.Progress;
import org.areaprotection.experiment.ScenarioJobs;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;

/** {@code experiment SCENARIO --out DIR}: every cell x seed x strategy of a scenario file. */
final class ExperimentCommand implements Command {
    @Override
    public String name() {
        return "experiment";
    }

    @Override
    public String summary() {
        return "run every cell x seed x strategy of a scenario file into a CSV";
    }

    @Override
    public String help() {
        return """
                usage: experiment SCENARIO --out DIR [--threads N] [--resume] [--shard i/n] [--strategy A,B] [--param K=V]

                Runs every cell (map x placement x ratio, sweeps expanded) x seed x strategy of the scenario
                file and appends one row per finished run to DIR/runs.csv (header in README.md, "Experiments")
                and its wall times to DIR/timings.csv. When all runs are done the files are rewritten sorted, so
                runs.csv is the same for any --threads and --shard split. DIR/batch.txt records what defines the
                batch (version, scenario digest, strategies, parameters, shard); --resume and merge check it.

                  --out DIR          output folder (required); an existing runs.csv needs --resume
                  --threads N        worker threads (default: all cores)
                  --resume           keep the finished rows of DIR/runs.csv and run only what is missing;
                                     refused (nothing changed) if DIR holds another batch
                  --shard i/n        run only the i-th of n deterministic parts (1 <= i <= n); join with merge
                  --strategy A,B     run these strategies instead of the scenario's list
                  --param K=V        a parameter on top of the scenario's (repeatable)
                """ + SemanticsFlag.HELP;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws Exception {
        Args args = new Args("experiment").option("--out").option("--threads").flag("--resume").option("--shard")
                .option("--strategy").option("--param").option(SemanticsFlag.FLAG).parse(argList);
        if (args.positional().size() != 1) {
            throw new InputException("experiment needs exactly one scenario file (see: experiment --help)");
        }
        Scenario scenario = Scenario.load(Path.of(args.positional().get(0)));
        Path outDir = Path.of(args.require("--out"));
        int threads = args.getInt("--threads", Runtime.getRuntime().availableProcessors(), 1);
        int[] shard = shard(args.get("--shard", "1/1"));
        List<String> strategies = args.has("--strategy") ? strategyList(args.get("--strategy", "")) : List.of();
        List<Job> jobs = ScenarioJobs.of(scenario, strategies, RunCommand.params(args));
        Semantics semantics = SemanticsFlag.of(args, scenario.semantics());
        for (Job j : jobs) {
            SemanticsFlag.check(semantics, List.of(j.strategy()), j.params());
        }
        ExperimentRunner.Options options = new ExperimentRunner.Options(threads, args.has("--resume"), shard[0], shard[1], semantics);
        int mine = ExperimentRunner.shard(jobs, shard[0], shard[1]).size();
        Progress progress = new Progress(scenario.name(), mine, err, Progress.stderrIsTerminal());
        long t0 = System.nanoTime();
        ExperimentRunner.Summary s = ExperimentRunner.run(jobs, outDir, options, progress, ScenarioJobs.origin(scenario));
        out.printf(java.util.Locale.ROOT, "%s: %d runs (%d new, %d already done) in %.1f s -> %s%n", scenario.name(), s.jobs(), s.ran(),
                s.skipped(), (System.nanoTime() - t0) / 1e9, s.file());
        return 0;
    }

    /** The names of {@code --strategy A,B}: none empty, none twice (each run's key names its strategy). */
    static List<String> strategyList(String text) {
        List<String> names = Arrays.asList(text.split(",", -1));
        for (int i = 0; i < names.size(); i++) {
            if (names.get(i).isBlank()) {
                throw new InputException("--strategy " + Echo.quote(text) + ": empty name in the list");
            }
            if (names.subList(0, i).contains(names.get(i))) {
                throw new InputException("--strategy " + Echo.quote(text) + ": strategy " + Echo.quote(names.get(i)) + " listed twice");
            }
        }
        return names;
    }

    static int[] shard(String text) {
        String[] p = text.split("/", -1);
        try {
            if (p.length == 2) {
                int i = Integer.parseInt(p[0].trim());
                int n = Integer.parseInt(p[1].trim());
                if (n >= 1 && i >= 1 && i <= n) {
                    return new int[] {i, n};
                }
            }
        } catch (NumberFormatException e) {
            // fall through to the message
        }
        throw new InputException("--shard " + Echo.quote(text) + ": expected i/n with 1 <= i <= n, e.g. 2/8");
    }
}
