package org.areaprotection.report;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.Tuning;
import org.areaprotection.scenario.Cell;

/**
 * The report of a {@link Tuning}: {@code tune.md} (Markdown) and the few lines {@code tune} prints. The
 * report is a function of the result; the only figures in it that change between reruns are the mean
 * allocation times (the column headed {@code alloc ms}).
 */
public final class TuningReport {
    /** The file name of the report inside the output folder. */
    public static final String FILE = "tune.md";

    private TuningReport() {
    }

    /** The training scores, lowest mean first; equal means keep candidate order (default, then grid). */
    public static List<Tuning.Score> ranked(List<Tuning.Score> training) {
        List<Tuning.Score> sorted = new ArrayList<>(training);
        // List.sort is stable, so equal means stay in candidate order: rank 1 is TuningScores.best.
        sorted.sort(Comparator.comparingDouble(Tuning.Score::mean));
        return sorted;
    }

    public static String markdown(Tuning.Result r) {
        Tuning.Config c = r.config();
        String strategy = c.strategy();
        int cells = c.scenario().cells().size();
        StringBuilder sb = new StringBuilder();
        sb.append("# Tuning ").append(strategy).append(" on ").append(c.scenario().name()).append("\n\n");
        sb.append("Scenario `").append(c.scenario().source()).append("`: ").append(cells).append(" cells (")
                .append(String.join(", ", c.scenario().mapNames())).append(" x ")
                .append(String.join(", ", c.scenario().placementLabels())).append(" x ")
                .append(String.join(", ", c.scenario().ratios().stream().map(Object::toString).toList()))
                .append("). Training seeds ").append(seedText(c.train())).append(", test seeds ")
                .append(seedText(c.test())).append(". Score: attackers arrived after step T, mean over runs, lower is better.\n\n");
        sb.append("The default setting `").append(strategy).append("` is the scenario's parameters as they are (")
                .append(c.scenario().params().isEmpty() ? "none: the registry defaults" : paramsText(c.scenario().params()))
                .append("); ties go to it, then to the earlier grid point.\n\n");

        sb.append("## Grid\n\n| key | values |\n|---|---|\n");
        for (Tuning.Axis a : c.grid()) {
            sb.append("| `").append(a.key()).append("` | ").append(String.join(", ", a.values())).append(" |\n");
        }
        int perSetting = cells * c.train().length;
        sb.append('\n').append(r.settings().size()).append(" settings (the default and ").append(r.settings().size() - 1)
                .append(" grid points) x ").append(cells).append(" cells x ").append(c.train().length).append(" seeds = ")
                .append(r.settings().size() * perSetting).append(" training runs, in `").append(Tuning.TRAIN_DIR).append("/runs.csv`.\n\n");

        sb.append("## Training\n\n| rank | setting | mean arrived | runs | alloc ms |\n|---:|---|---:|---:|---:|\n");
        int rank = 1;
        for (Tuning.Score s : ranked(r.training())) {
            String name = "`" + s.setting().label() + "`" + (s.setting().isDefault() ? " (default)" : "");
            if (s.setting() == r.chosen()) {
                name = "**" + name + "**";
            }
            sb.append("| ").append(rank++).append(" | ").append(name).append(" | ").append(num(s.mean())).append(" | ")
                    .append(s.runs()).append(" | ").append(String.format(Locale.ROOT, "%.1f", s.allocationMs())).append(" |\n");
        }
        Tuning.Score chosenTrain = scoreOf(r.training(), r.chosen());
        Tuning.Score defaultTrain = r.training().get(0);
        sb.append("\nChosen: `").append(r.chosen().label()).append("`, training mean ").append(num(chosenTrain.mean()));
        if (r.chosen().isDefault()) {
            sb.append(" (the default setting: no grid point did better).\n\n");
        } else {
            sb.append(" against ").append(num(defaultTrain.mean())).append(" for the default.\n\n");
            comparison(sb, r.trainPaired());
        }

        sb.append("## Test\n\n");
        int testRuns = cells * c.test().length;
        if (r.chosen().isDefault()) {
            sb.append("The default setting was chosen, so only it ran on the test seeds: mean ")
                    .append(num(r.testDefault().mean())).append(" over ").append(r.testDefault().runs()).append(" runs.\n\n");
        } else {
            double d = r.testChosen().mean() - r.testDefault().mean();
            sb.append("| setting | training mean | test mean |\n|---|---:|---:|\n");
            sb.append("| chosen `").append(r.chosen().label()).append("` | ").append(num(chosenTrain.mean())).append(" | ")
                    .append(num(r.testChosen().mean())).append(" |\n");
            sb.append("| default `").append(strategy).append("` | ").append(num(defaultTrain.mean())).append(" | ")
                    .append(num(r.testDefault().mean())).append(" |\n\n");
            CellStats paired = r.testPaired().difference();
            boolean withinNoise = d != 0 && paired.n() >= 2 && Math.abs(paired.mean()) <= paired.ci95();
            sb.append(testRuns).append(" runs each, in `").append(Tuning.TEST_DIR).append("/runs.csv`. On the test seeds the chosen setting is ")
                    .append(withinNoise ? "not told apart from the default: the difference lies within its 95% interval"
                            : d < 0 ? "better than the default" : d > 0 ? "worse than the default: the training gain does not carry over"
                            : "as good as the default")
                    .append(".\n\n");
            comparison(sb, r.testPaired());
        }
        sb.append("Per cell, mean ± sd over the test seeds:\n\n| map | placement | ratio | default |");
        if (!r.chosen().isDefault()) {
            sb.append(" chosen | chosen - default |");
        }
        sb.append(r.chosen().isDefault() ? "\n|---|---|---|---:|\n" : "\n|---|---|---|---:|---:|---:|\n");
        Map<String, CellStats> st = r.testCells();
        for (Cell cell : c.scenario().cells()) {
            String ratio = cell.ratio().toString();
            CellStats def = st.get(CellStats.cellKey(cell.mapName(), cell.placementLabel(), ratio, strategy));
            sb.append("| ").append(cell.mapName()).append(" | ").append(cell.placementLabel()).append(" | ").append(ratio)
                    .append(" | ").append(stats(def)).append(" |");
            if (!r.chosen().isDefault()) {
                CellStats ch = st.get(CellStats.cellKey(cell.mapName(), cell.placementLabel(), ratio, r.chosen().label()));
                sb.append(' ').append(stats(ch)).append(" | ").append(signed(ch.mean() - def.mean())).append(" |");
            }
            sb.append('\n');
        }
        return sb.toString();
    }

    /** The lines {@code tune} prints on stdout (without the timing line). */
    public static String summary(Tuning.Result r) {
        Tuning.Score chosenTrain = scoreOf(r.training(), r.chosen());
        Tuning.Score defaultTrain = r.training().get(0);
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "training (seeds %s): %d settings, %d runs (%d new); best %s mean %s, default %s%n",
                seedText(r.config().train()), r.settings().size(), r.trainRuns().jobs(), r.trainRuns().ran(),
                r.chosen().label(), num(chosenTrain.mean()), num(defaultTrain.mean())));
        if (r.chosen().isDefault()) {
            sb.append(String.format(Locale.ROOT, "test (seeds %s): default kept, mean %s over %d runs%n",
                    seedText(r.config().test()), num(r.testDefault().mean()), r.testDefault().runs()));
        } else {
            sb.append(String.format(Locale.ROOT, "test (seeds %s): chosen %s, default %s (%s) over %d runs each%n",
                    seedText(r.config().test()), num(r.testChosen().mean()), num(r.testDefault().mean()),
                    signed(r.testChosen().mean() - r.testDefault().mean()), r.testDefault().runs()));
        }
        return sb.toString();
    }

    /** Chosen against default, run by run, as a short list. */
    private static void comparison(StringBuilder sb, Tuning.Paired p) {
        CellStats d = p.difference();
        sb.append("- chosen - default, mean arrivals per run: ").append(signed(d.mean()));
        if (d.n() >= 2) {
            double ci = d.ci95();
            sb.append(String.format(Locale.ROOT, " ± %.2f (95%% interval over the %d paired runs%s)", ci, d.n(),
                    Math.abs(d.mean()) <= ci ? "; it includes 0, so the difference may be noise" : ""));
        }
        sb.append("\n- run by run (same cell and seed): fewer arrivals in ").append(p.better()).append(", more in ")
                .append(p.worse()).append(", as many in ").append(p.equal()).append("\n\n");
    }

    private static Tuning.Score scoreOf(List<Tuning.Score> scores, Tuning.Setting s) {
        for (Tuning.Score x : scores) {
            if (x.setting() == s) {
                return x;
            }
        }
        throw new IllegalArgumentException("no score for " + s.label());
    }

    private static String paramsText(org.areaprotection.Params p) {
        List<String> kv = new ArrayList<>();
        p.asMap().forEach((k, v) -> kv.add("`" + k + "=" + v + "`"));
        return String.join(" ", kv);
    }

    private static String stats(CellStats s) {
        return String.format(Locale.ROOT, "%.2f ± %.2f", s.mean(), s.sd());
    }

    static String num(double v) {
        return String.format(Locale.ROOT, "%.2f", v);
    }

    static String signed(double v) {
        return String.format(Locale.ROOT, "%+.2f", v);
    }

    /** Seeds as a short text: {@code 1..5} for a run of consecutive seeds, else a comma list. */
    static String seedText(long[] seeds) {
        boolean consecutive = seeds.length > 2;
        for (int i = 1; i < seeds.length && consecutive; i++) {
            consecutive = seeds[i] == seeds[i - 1] + 1;
        }
        if (consecutive) {
            return seeds[0] + ".." + seeds[seeds.length - 1];
        }
        return String.join(",", Arrays.stream(seeds).mapToObj(String::valueOf).toList());
    }
}
