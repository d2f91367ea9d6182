package org.areaprotection.report;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.Column;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.strategy.Strategies;

/**
 * {@code report DIR}: Markdown tables and SVG figures for any experiment folder's {@code runs.csv}. Per map,
 * the mean ± sd of arrivals per cell (placement x ratio) and strategy ({@link Tables}); for two-sided
 * runs one such table per attackers' strategy, then the defender x attacker matrix (mean arrivals over
 * the map's cells and seeds) with each defence's worst case and best-responding attacker and the most
 * robust defence (best worst case), the same over all maps, and how often each adaptive attacker beats
 * {@code fixed}. Figures: arrivals over time per map (and per defence for two-sided runs). Writes
 * {@code DIR/report.md} and {@code DIR/figures/}, each file whole or not at all ({@link AtomicFile}).
 */
public final class Report {
    /** The report's file name inside the folder. */
    public static final String FILE = "report.md";

    private Report() {
    }

    /**
     * Writes the report of {@code dir}.
     *
     * @return the report's path
     * @throws InputException when the folder has no results file or it holds no rows
     */
    public static Path write(Path dir) {
        Path csv = dir.resolve(ExperimentRunner.RUNS_FILE);
        if (!Files.isRegularFile(csv)) {
            throw new InputException(dir + ": no " + ExperimentRunner.RUNS_FILE + " (report reads an experiment's output folder)");
        }
        List<ResultsCsv.Row> rows = ResultsCsv.read(csv);
        if (rows.isEmpty()) {
            throw new InputException(csv + ": no runs to report");
        }
        Map<String, String> figures = new LinkedHashMap<>();
        String text = markdown(dir.getFileName() == null ? dir.toString() : dir.getFileName().toString(), rows, figures);
        for (Map.Entry<String, String> f : figures.entrySet()) {
            AtomicFile.writeText(dir.resolve("figures").resolve(f.getKey()), f.getValue());
        }
        Path out = dir.resolve(FILE);
        AtomicFile.writeText(out, text);
        return out;
    }

    /** The report's text; fills {@code figures} (file name -> SVG) with the figures it links. */
    static String markdown(String name, List<ResultsCsv.Row> rows, Map<String, String> figures) {
        List<String> maps = distinct(rows, Column.MAP);
        List<String> placements = distinct(rows, Column.PLACEMENT);
        List<String> ratios = distinct(rows, Column.RATIO);
        List<String> defences = defences(rows);
        List<String> attacks = attacks(rows);
        boolean twoSided = rows.stream().anyMatch(ResultsCsv.Row::twoSided);
        PaperTables paper = PaperTables.load();
        StringBuilder sb = new StringBuilder("# Report: ").append(name).append("\n\n");
        sb.append(rows.size()).append(" runs: ").append(maps.size()).append(" maps, ").append(placements.size())
                .append(" placements, ").append(ratios.size()).append(" ratios, defences ").append(String.join(", ", defences));
        if (twoSided) {
            sb.append(", attackers ").append(String.join(", ", attacks));
        }
        sb.append(". Attackers arrived (lower is better for the defence), mean ± sd over the seeds; the best defence of "
                + "each row in bold.\n\n");
        if (twoSided) {
            matrices(sb, rows, maps, defences, attacks, placements, ratios);
        }
        for (String map : maps) {
            List<ResultsCsv.Row> ofMap = rows.stream().filter(r -> r.get(Column.MAP).equals(map)).toList();
            sb.append("## ").append(Tables.title(map)).append("\n\n");
            for (String attack : attacks) {
                List<ResultsCsv.Row> some = ofMap.stream().filter(r -> r.attackerStrategy().equals(attack)).toList();
                if (twoSided) {
                    sb.append("### Attackers `").append(attack).append("`\n\n");
                }
                sb.append(Tables.markdown(map, placements, ratios, defences, CellStats.byCell(some), paper)).append('\n');
            }
            if (twoSided) {
                for (String d : defences) {
                    String file = map + "-" + d + ".svg";
                    figures.put(file, Figures.overTime(ofMap.stream().filter(r -> r.strategy().equals(d)).toList(), attacks,
                            Tables.title(map) + ": " + d + " against each attacker strategy (mean over cells and seeds)",
                            ResultsCsv.Row::attackerStrategy));
                    sb.append("![").append(d).append(" on ").append(map).append("](figures/").append(file).append(")\n");
                }
            } else {
                String file = map + ".svg";
                figures.put(file, Figures.overTime(ofMap, defences, Tables.title(map) + " (mean over cells and seeds)"));
                sb.append("![").append(map).append("](figures/").append(file).append(")\n");
            }
            sb.append('\n');
        }
        return sb.toString();
    }

    private static void matrices(StringBuilder sb, List<ResultsCsv.Row> rows, List<String> maps, List<String> defences,
            List<String> attacks, List<String> placements, List<String> ratios) {
        sb.append("## Defender x attacker\n\n");
        sb.append("Mean attackers arrived over the map's cells and seeds. *Worst case*: the most arrivals any attacker "
                + "strategy gets against the defence; *best response*: that attacker strategy. The most robust defence has "
                + "the best worst case.\n\n");
        List<String> scopes = new ArrayList<>(maps);
        scopes.add(null);
        for (String map : scopes) {
            sb.append("### ").append(map == null ? "All maps" : Tables.title(map)).append("\n\n");
            matrix(sb, rows, map, defences, attacks);
        }
        adaptive(sb, rows, maps, defences, attacks, placements, ratios);
    }

    /**
     * The section of {@code results/README.md} on a two-sided experiment folder ({@code paper} writes it
     * when {@code results/adversarial/runs.csv} exists): the matrix over all maps with the most robust
     * defence, how each defence degrades against adaptive attackers, and in how many cells each adaptive
     * attacker beats {@code fixed}. Empty when the rows are one-sided.
     */
    public static String summary(List<ResultsCsv.Row> rows, String folder) {
        if (rows.stream().noneMatch(ResultsCsv.Row::twoSided)) {
            return "";
        }
        List<String> maps = distinct(rows, Column.MAP);
        List<String> placements = distinct(rows, Column.PLACEMENT);
        List<String> ratios = distinct(rows, Column.RATIO);
        List<String> defences = defences(rows);
        List<String> attacks = attacks(rows);
        Set<Long> seeds = new java.util.TreeSet<>();
        rows.forEach(r -> seeds.add(r.number(Column.SEED)));
        StringBuilder sb = new StringBuilder("## Attackers that fight back\n\n");
        sb.append("Every defence against attackers that keep their targets (`fixed`, the paper's) and adaptive ones (")
                .append(String.join(", ", attacks.stream().filter(a -> !a.equals("fixed")).map(a -> "`" + a + "`").toList()))
                .append("), on the paper's ").append(maps.size() * placements.size() * ratios.size()).append(" cells with ")
                .append(seeds.size()).append(" seeds each (").append(rows.size()).append(" runs, [").append(folder)
                .append("/runs.csv](").append(folder).append("/runs.csv)); per map and per cell in [").append(folder)
                .append("/report.md](").append(folder).append("/report.md).\n\n");
        sb.append("### All maps\n\n");
        String robust = matrix(sb, rows, null, defences, attacks);
        sb.append("Against adaptive attackers each defence loses (mean attackers arrived over all cells, the worst "
                + "adaptive attacker against `fixed`): ");
        List<String> parts = new ArrayList<>();
        for (String d : defences) {
            double base = CellStats.of(arrivals(rows, null, null, null, d, "fixed")).mean();
            double worst = Double.NEGATIVE_INFINITY;
            String by = "";
            for (String a : attacks) {
                if (!a.equals("fixed")) {
                    double v = CellStats.of(arrivals(rows, null, null, null, d, a)).mean();
                    if (v > worst) {
                        worst = v;
                        by = a;
                    }
                }
            }
            parts.add(String.format(Locale.ROOT, "%s %+.1f (%s)", d, worst - base, by));
        }
        sb.append(String.join(", ", parts)).append(". The most robust defence is **").append(robust).append("**.\n\n");
        adaptive(sb, rows, maps, defences, attacks, placements, ratios);
        return sb.toString();
    }

    /** One defender x attacker table over the rows of {@code map} (null: all); returns the most robust defence. */
    private static String matrix(StringBuilder sb, List<ResultsCsv.Row> rows, String map, List<String> defences, List<String> attacks) {
        {
            sb.append("| defence |");
            StringBuilder rule = new StringBuilder("|---|");
            for (String a : attacks) {
                sb.append(' ').append(a).append(" |");
                rule.append("---:|");
            }
            sb.append(" worst case | best response |\n").append(rule).append("---:|---|\n");
            String robust = null;
            double robustWorst = Double.POSITIVE_INFINITY;
            for (String d : defences) {
                sb.append("| ").append(d).append(" |");
                double worst = Double.NEGATIVE_INFINITY;
                String best = "–";
                for (String a : attacks) {
                    CellStats c = CellStats.of(arrivals(rows, map, null, null, d, a));
                    sb.append(c.n() == 0 ? " – |" : String.format(Locale.ROOT, " %.1f ± %.1f |", c.mean(), c.sd()));
                    if (c.n() > 0 && c.mean() > worst) {
                        worst = c.mean();
                        best = a;
                    }
                }
                sb.append(String.format(Locale.ROOT, " %.1f | %s |%n", worst, best));
                if (worst < robustWorst) {
                    robustWorst = worst;
                    robust = d;
                }
            }
            sb.append("\nMost robust defence: **").append(robust).append(String.format(Locale.ROOT, "** (worst case %.1f).%n%n", robustWorst));
            return robust;
        }
    }

    /** How often, per defence, each adaptive attacker beats fixed, cell by cell, and the change of the mean. */
    private static void adaptive(StringBuilder sb, List<ResultsCsv.Row> rows, List<String> maps, List<String> defences,
            List<String> attacks, List<String> placements, List<String> ratios) {
        sb.append("### Adaptive attackers against `fixed`\n\n");
        sb.append("Cells (map, placement, ratio) in which each attacker strategy's mean arrivals exceed those of `fixed` "
                + "against the same defence, out of ").append(maps.size() * placements.size() * ratios.size())
                .append("; and the change of the mean over all cells.\n\n");
        List<String> adaptive = attacks.stream().filter(a -> !a.equals("fixed")).toList();
        sb.append("| defence |");
        StringBuilder rule = new StringBuilder("|---|");
        for (String a : adaptive) {
            sb.append(' ').append(a).append(" beats fixed | ").append(a).append(" change |");
            rule.append("---:|---:|");
        }
        sb.append('\n').append(rule).append('\n');
        List<String> unbeaten = new ArrayList<>(); // defences no adaptive attacker beats in most cells
        List<String> beaten = new ArrayList<>();
        for (String d : defences) {
            sb.append("| ").append(d).append(" |");
            double base = CellStats.of(arrivals(rows, null, null, null, d, "fixed")).mean();
            int mostWins = -1;
            String byWhom = "";
            int ofCells = 0;
            for (String a : adaptive) {
                int wins = 0;
                int cells = 0;
                for (String map : maps) {
                    for (String p : placements) {
                        for (String r : ratios) {
                            List<Integer> f = arrivals(rows, map, p, r, d, "fixed");
                            List<Integer> x = arrivals(rows, map, p, r, d, a);
                            if (!f.isEmpty() && !x.isEmpty()) {
                                cells++;
                                if (CellStats.of(x).mean() > CellStats.of(f).mean()) {
                                    wins++;
                                }
                            }
                        }
                    }
                }
                double mean = CellStats.of(arrivals(rows, null, null, null, d, a)).mean();
                sb.append(String.format(Locale.ROOT, " %d/%d | %+.1f |", wins, cells, mean - base));
                if (wins > mostWins) {
                    mostWins = wins;
                    byWhom = a;
                    ofCells = cells;
                }
            }
            sb.append('\n');
            if (2 * mostWins > ofCells) {
                beaten.add(d + " (" + byWhom + ", " + mostWins + "/" + ofCells + ")");
            } else {
                unbeaten.add(d);
            }
        }
        sb.append('\n');
        if (adaptive.isEmpty()) {
            return;
        }
        if (unbeaten.isEmpty()) {
            sb.append("Every defence is beaten by an adaptive attacker in most cells: ").append(String.join(", ", beaten))
                    .append(". The matrix shows no defence that these attackers fail to exploit, so it calls for no further "
                            + "attacker strategy.\n\n");
        } else {
            sb.append("No adaptive attacker beats `fixed` in most cells against ").append(String.join(", ", unbeaten))
                    .append(": a defence these attackers do not exploit").append(beaten.isEmpty() ? "" : "; beaten in most cells: "
                            + String.join(", ", beaten)).append(".\n\n");
        }
    }

    /** Arrivals of the rows matching every non-null filter. */
    private static List<Integer> arrivals(List<ResultsCsv.Row> rows, String map, String placement, String ratio, String defence,
            String attack) {
        List<Integer> out = new ArrayList<>();
        for (ResultsCsv.Row r : rows) {
            if ((map == null || r.get(Column.MAP).equals(map)) && (placement == null || r.get(Column.PLACEMENT).equals(placement))
                    && (ratio == null || r.get(Column.RATIO).equals(ratio)) && r.strategy().equals(defence)
                    && r.attackerStrategy().equals(attack)) {
                out.add(r.arrived());
            }
        }
        return out;
    }

    /** Registered names in registration order (fixed first, the paper's strategies first), then the rest as found. */
    /** The defences the rows hold, in registry order. */
    private static List<String> defences(List<ResultsCsv.Row> rows) {
        return registryOrder(distinct(rows, Column.STRATEGY), Strategies.names());
    }

    /** The attackers' strategies the rows hold, in registry order ({@code fixed} for one-sided rows). */
    private static List<String> attacks(List<ResultsCsv.Row> rows) {
        return registryOrder(new ArrayList<>(new LinkedHashSet<>(rows.stream().map(ResultsCsv.Row::attackerStrategy).toList())),
                AttackerStrategies.names());
    }

    private static List<String> registryOrder(List<String> names, List<String> registry) {
        List<String> out = new ArrayList<>();
        for (String r : registry) {
            if (names.contains(r)) {
                out.add(r);
            }
        }
        for (String n : names) {
            if (!out.contains(n)) {
                out.add(n);
            }
        }
        return out;
    }

    private static List<String> distinct(List<ResultsCsv.Row> rows, Column c) {
        Set<String> s = new LinkedHashSet<>();
        for (ResultsCsv.Row r : rows) {
            s.add(r.get(c));
        }
        return List.copyOf(s);
    }
}
