package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.report.Report;

/** {@code report DIR}: tables and figures for an experiment folder's runs.csv. */
final class ReportCommand implements Command {
    @Override
    public String name() {
        return "report";
    }

    @Override
    public String summary() {
        return "Markdown tables and SVG figures for any experiment folder's runs.csv";
    }

    @Override
    public String help() {
        return """
                usage: report DIR

                Reads DIR/runs.csv (written by experiment, paper or merge) and writes DIR/report.md and
                DIR/figures/*.svg: per map the mean ± sd of attackers arrived per cell (placement x ratio)
                and defence; for two-sided runs (a scenario with attacker-strategies) one such table per
                attackers' strategy, the defender x attacker matrix per map and over all maps with each
                defence's worst case and best-responding attacker, the most robust defence (best worst
                case), and in how many cells each adaptive attacker beats fixed. Each file is written whole
                or not at all; runs.csv is not changed.
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("report").parse(argList);
        if (args.positional().size() != 1) {
            throw new InputException("report needs one experiment folder (see: report --help)");
        }
        Path written = Report.write(Path.of(args.positional().get(0)));
        out.println("wrote " + written);
        return 0;
    }
}
