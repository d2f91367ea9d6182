package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.experiment.ExperimentRunner;

/** {@code merge DIR... --out DIR}: joins the results of shards into one table. */
final class MergeCommand implements Command {
    @Override
    public String name() {
        return "merge";
    }

    @Override
    public String summary() {
        return "join the runs.csv of experiment shards into one";
    }

    @Override
    public String help() {
        return """
                usage: merge DIR... --out DIR

                Joins the runs.csv files written by `experiment --shard i/n` into OUT/runs.csv, sorted in the
                canonical row order, so merged shards equal an unsharded run (timing columns aside). A run that
                appears in two inputs must have the same results in both.

                  DIR...        shard output folders (or runs.csv files)
                  --out DIR     where to write the merged runs.csv
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("merge").option("--out").parse(argList);
        if (args.positional().isEmpty()) {
            throw new InputException("merge needs at least one shard folder (see: merge --help)");
        }
        List<Path> dirs = new ArrayList<>();
        for (String d : args.positional()) {
            dirs.add(Path.of(d));
        }
        Path outDir = Path.of(args.require("--out"));
        int rows = ExperimentRunner.merge(dirs, outDir);
        out.println("merged " + rows + " runs from " + dirs.size() + " folders into " + outDir.resolve(ExperimentRunner.RUNS_FILE));
        return 0;
    }
}
