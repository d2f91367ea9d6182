package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.prototype.CrossCheckReport;

/** {@code crosscheck}: replays the authors' prototype's recorded runs under both semantics and reports where they differ. */
final class CrossCheckCommand implements Command {
    static final String DEFAULT_DIR = "scenarios/crosscheck";

    @Override
    public String name() {
        return "crosscheck";
    }

    @Override
    public String summary() {
        return "compare with the authors' prototype run for run (RND, GRD, SIM)";
    }

    @Override
    public String help() {
        return """
                usage: crosscheck [DIR] [--out FILE]

                Replays every run recorded in DIR (default %s) under --semantics prototype and
                --semantics standard (seed 1) and prints, as Markdown, per instance and strategy the
                prototype's count, ours under both semantics, the first round where they differ (or the
                prototype's failure instead of a count) and the per-round counts. Where SIM differs after a
                tie that the prototype broke by its hash-map order, other tie orders are tried.

                DIR holds instances/NAME.txt (prototype input files, as run --instance reads them) and
                prototype-runs.csv with the columns instance,strategy,arrived,rounds,seconds,arrived_per_round
                (strategy RND, GRD or SIM; arrived_per_round space separated; a failed run has the numeric
                fields empty and its failure in the last column). See scenarios/crosscheck/README.md.

                  --out FILE   also write the report to FILE (replaced whole, never half-written)
                """.formatted(DEFAULT_DIR);
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws Exception {
        Args args = new Args("crosscheck").option("--out").parse(argList);
        if (args.positional().size() > 1) {
            throw new InputException("unexpected argument '" + args.positional().get(1) + "' (see: crosscheck --help)");
        }
        Path dir = Path.of(args.positional().isEmpty() ? DEFAULT_DIR : args.positional().get(0));
        String report = CrossCheckReport.markdown(dir, CrossCheckReport.replay(dir));
        out.print(report);
        if (args.has("--out")) {
            AtomicFile.writeText(Path.of(args.get("--out", null)), report);
        }
        return 0;
    }
}
