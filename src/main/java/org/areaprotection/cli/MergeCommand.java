package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.experiment.ShardMerge;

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
                usage: merge DIR... --out DIR [--partial]

                Joins the runs.csv files written by `experiment --shard i/n` into OUT/runs.csv (their
                timings.csv into OUT/timings.csv), sorted in the canonical row order, so merged shards equal an
                unsharded run byte for byte. Everything is checked before anything is written: OUT/runs.csv must
                not exist; each input must be a whole results file (no torn last line, valid fields); the
                shards' batch.txt must describe one batch; all shards 1..n must be there; a run that appears in
                two inputs must have the same results in both.

                  DIR...        shard output folders (or runs.csv files)
                  --out DIR     where to write the merged runs.csv (must not hold one yet)
                  --partial     merge even if shards are missing, and name them; `experiment --resume` into
                                OUT then runs what they lacked
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("merge").option("--out").flag("--partial").parse(argList);
        if (args.positional().isEmpty()) {
            throw new InputException("merge needs at least one shard folder (see: merge --help)");
        }
        List<Path> dirs = new ArrayList<>();
        for (String d : args.positional()) {
            dirs.add(Path.of(d));
        }
        Path outDir = Path.of(args.require("--out"));
        ShardMerge.Merged m = ShardMerge.merge(dirs, outDir, args.has("--partial"));
        out.println("merged " + m.rows() + " runs from " + dirs.size() + " folders into " + m.file());
        if (!m.missingShards().isEmpty()) {
            err.println("merge: partial: missing shards " + m.missingShards() + " of " + m.shardCount());
        }
        if (!m.recorded()) {
            err.println("merge: the inputs have no batch records (written by an older version): shards not checked");
        }
        return 0;
    }
}
