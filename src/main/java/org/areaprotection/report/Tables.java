package org.areaprotection.report;

import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.areaprotection.experiment.CellStats;

/**
 * Markdown tables in the paper's layout: one table per map, rows placement x ratio, one column per
 * strategy with our mean and standard deviation of arrivals over the seeds, and the paper's mean beside
 * it where the paper reported one.
 */
final class Tables {
    private Tables() {
    }

    /** Human title of a map name. */
    public static String title(String map) {
        return switch (map) {
            case "orthogonal-rooms" -> "Orthogonal rooms";
            case "ruins" -> "Ruins";
            case "waterfront" -> "Waterfront (substitute map: a window of MovingAI mysticisles)";
            case "dark-forest" -> "Dark forest";
            case "empty" -> "Empty";
            default -> map;
        };
    }

    /**
     * One table for {@code map}.
     *
     * @param strategies column order; strategies without rows are left out
     */
    public static String markdown(String map, List<String> placements, List<String> ratios, List<String> strategies,
            Map<String, CellStats> stats, PaperTables paper) {
        StringBuilder head = new StringBuilder("| placement | \\|D\\|:\\|A\\| |");
        StringBuilder rule = new StringBuilder("|---|---|");
        List<String> present = strategies.stream()
                .filter(s -> placements.stream().anyMatch(p -> ratios.stream().anyMatch(r -> stats.containsKey(CellStats.cellKey(map, p, r, s)))))
                .toList();
        for (String s : present) {
            head.append(' ').append(s).append(" |");
            rule.append("---:|");
            Optional<String> col = PaperTables.paperColumn(s);
            if (col.isPresent()) {
                head.append(" paper ").append(col.get()).append(" |");
                rule.append("---:|");
            }
        }
        StringBuilder sb = new StringBuilder();
        sb.append(head).append('\n').append(rule).append('\n');
        for (String p : placements) {
            for (String r : ratios) {
                sb.append("| ").append(p).append(" | ").append(r).append(" |");
                double best = Double.POSITIVE_INFINITY;
                for (String s : present) {
                    CellStats c = stats.get(CellStats.cellKey(map, p, r, s));
                    if (c != null) {
                        best = Math.min(best, c.mean());
                    }
                }
                for (String s : present) {
                    CellStats c = stats.get(CellStats.cellKey(map, p, r, s));
                    if (c == null) {
                        sb.append(" – |");
                    } else {
                        String cell = String.format(Locale.ROOT, "%.1f ± %.1f", c.mean(), c.sd());
                        sb.append(' ').append(c.mean() == best ? "**" + cell + "**" : cell).append(" |");
                    }
                    if (PaperTables.paperColumn(s).isPresent()) {
                        Optional<Double> v = paper.value(map, p, r, s);
                        sb.append(' ').append(v.map(x -> String.format(Locale.ROOT, "%.1f", x)).orElse("–")).append(" |");
                    }
                }
                sb.append('\n');
            }
        }
        return sb.toString();
    }
}
