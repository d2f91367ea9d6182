package org.areaprotection.report;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.ResultsCsv;

/**
 * The section of the results index that puts the paper's tables under both semantics side by side:
 * for random, greedy and bottleneck, our mean under {@code --semantics standard}, under
 * {@code --semantics prototype} (from {@code results/prototype/}) and the paper's, per cell; then the
 * paper's findings checked again on the prototype-semantics numbers.
 */
public final class SemanticsComparison {
    /** Where {@code paper --semantics prototype} writes, relative to the standard results. */
    public static final String DIR = "prototype";
    private static final List<String> STRATEGIES = List.of("random", "greedy", "bottleneck");

    private SemanticsComparison() {
    }

    /** The section, or empty when {@code out/prototype} holds no complete prototype-semantics results. */
    static Optional<String> markdown(Path out, Map<String, CellStats> standard, PaperTables paper) {
        Path dir = out.resolve(DIR);
        Path matrix = dir.resolve(PaperReproduction.MATRIX).resolve(ExperimentRunner.RUNS_FILE);
        Path side = dir.resolve(PaperReproduction.SIDE_BY_SIDE).resolve(ExperimentRunner.RUNS_FILE);
        Path opposite = dir.resolve(PaperReproduction.OPPOSITE).resolve(ExperimentRunner.RUNS_FILE);
        if (!Files.isRegularFile(matrix) || !Files.isRegularFile(side) || !Files.isRegularFile(opposite)) {
            return Optional.empty();
        }
        List<ResultsCsv.Row> rows = ResultsCsv.read(matrix);
        Map<String, CellStats> prototype = CellStats.byCell(rows);
        StringBuilder sb = new StringBuilder("## Standard and prototype semantics side by side\n\n");
        sb.append("The same runs played under `--semantics prototype` (the authors' 2017 prototype reproduced run for run, ")
                .append("checked against the prototype itself in [crosscheck.md](crosscheck.md)); all of its tables, figures and ")
                .append("findings are in [prototype/README.md](prototype/README.md). Means over 10 seeds: `std` ours under ")
                .append("the standard semantics, `proto` under the prototype's, `paper` the paper's; the best of `std` ")
                .append("and of `proto` among the three strategies per row in bold.\n\n");
        for (String map : PaperGrid.MAPS) {
            sb.append("### ").append(Tables.title(map)).append("\n\n");
            sb.append("| placement | \\|D\\|:\\|A\\| |");
            StringBuilder rule = new StringBuilder("|---|---|");
            for (String s : STRATEGIES) {
                String col = PaperTables.paperColumn(s).orElse(s);
                sb.append(' ').append(col).append(" std | ").append(col).append(" proto | ").append(col).append(" paper |");
                rule.append("---:|---:|---:|");
            }
            sb.append('\n').append(rule).append('\n');
            for (String p : PaperGrid.PLACEMENTS) {
                for (String r : PaperGrid.RATIOS) {
                    double bestStd = best(standard, map, p, r);
                    double bestProto = best(prototype, map, p, r);
                    sb.append("| ").append(p).append(" | ").append(r).append(" |");
                    for (String s : STRATEGIES) {
                        sb.append(' ').append(mean(standard.get(CellStats.cellKey(map, p, r, s)), bestStd)).append(" |");
                        sb.append(' ').append(mean(prototype.get(CellStats.cellKey(map, p, r, s)), bestProto)).append(" |");
                        sb.append(' ').append(paper.value(map, p, r, s).map(v -> String.format(Locale.ROOT, "%.1f", v)).orElse("–"))
                                .append(" |");
                    }
                    sb.append('\n');
                }
            }
            sb.append('\n');
        }
        String findings = Findings.markdown(prototype, ResultsCsv.read(side), ResultsCsv.read(opposite), paper,
                PaperReproduction.ordered(rows));
        // the closing prose of the findings is about the standard semantics' runs: said once, above
        int why = findings.indexOf("Where min-cut and multi-stage lose");
        if (why < 0) {
            why = findings.indexOf("### Why our numbers differ");
        }
        if (why > 0) {
            findings = findings.substring(0, why);
        }
        sb.append(findings.replaceFirst("## Agreement with the paper's findings",
                "### The paper's findings under the prototype's semantics")
                .replaceFirst("checked on our numbers by the `paper` command itself\\.",
                        "checked on our prototype-semantics numbers (under the standard semantics: the section above)."));
        return Optional.of(sb.toString());
    }

    private static double best(Map<String, CellStats> stats, String map, String p, String r) {
        double best = Double.POSITIVE_INFINITY;
        for (String s : STRATEGIES) {
            CellStats c = stats.get(CellStats.cellKey(map, p, r, s));
            if (c != null) {
                best = Math.min(best, c.mean());
            }
        }
        return best;
    }

    private static String mean(CellStats c, double best) {
        if (c == null) {
            return "–";
        }
        String v = String.format(Locale.ROOT, "%.1f", c.mean());
        return c.mean() == best ? "**" + v + "**" : v;
    }
}
