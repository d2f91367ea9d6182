package org.areaprotection.calibration;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.areaprotection.scenario.Cell;
import org.areaprotection.sim.Semantics;

/** The report of a calibration: {@code OUT/calibration.md}, and a few lines for stdout. */
public final class CalibrationReport {
    /** The report's file name in the output folder. */
    public static final String FILE = "calibration.md";
    /** How many of the ranking the report lists. */
    static final int LISTED = 20;

    private CalibrationReport() {
    }

    /** The stdout summary: chosen candidate and its test gaps beside the current map's. */
    public static String summary(Calibration.Result r) {
        StringBuilder sb = new StringBuilder();
        Calibration.Config c = r.config();
        sb.append(String.format(Locale.ROOT, "%s: %d candidates (%d dropped), chosen %s (%s)%n", c.mapName(), r.ranking().size(),
                r.dropped().size(), r.chosen().label(), r.chosen().description()));
        for (Calibration.Tested t : r.tests()) {
            sb.append(String.format(Locale.ROOT, "  test %-9s %-28s %s gap %s, held-out %s gap %s%n", t.semantics().key(),
                    t.candidate().label(), String.join("+", c.fit()), num(t.fitGap()), String.join("+", c.heldOut()), num(t.heldOutGap())));
        }
        return sb.toString();
    }

    /** The whole report as Markdown. */
    public static String markdown(Calibration.Result r) {
        Calibration.Config c = r.config();
        StringBuilder sb = new StringBuilder();
        sb.append("# Calibration of ").append(c.mapName()).append("\n\n");
        sb.append("Scenario `").append(c.scenario().name()).append("`, target `").append(c.target().source()).append("`; fitted on ")
                .append(String.join(", ", c.fit())).append(" under `--semantics ").append(c.semantics().key())
                .append("`, held out: ").append(c.heldOut().isEmpty() ? "none" : String.join(", ", c.heldOut())).append(".\n");
        sb.append("Fitting seeds ").append(seeds(c.fitSeeds())).append(" (coarse stage: the first ").append(c.coarse())
                .append(", all candidates; fine stage: the ").append(c.keep()).append(" best and the current map), test seeds ")
                .append(seeds(c.testSeeds())).append(" (never used to choose). Gap: root mean square of mean arrivals minus target over ")
                .append("the cells and columns with a target.\n\n");
        sb.append("Chosen: **").append(r.chosen().label()).append("**, ").append(r.chosen().description()).append(".\n\n");

        sb.append("## On the test seeds\n\n| semantics | candidate | fitted gap (").append(String.join("+", c.fit()))
                .append(") | held-out gap (").append(String.join("+", c.heldOut())).append(") |\n|---|---|---|---|\n");
        for (Calibration.Tested t : r.tests()) {
            sb.append("| ").append(t.semantics().key()).append(" | ").append(t.candidate().label()).append(" | ").append(num(t.fitGap()))
                    .append(" | ").append(num(t.heldOutGap())).append(" |\n");
        }
        List<String> columns = new ArrayList<>(c.fit());
        columns.addAll(c.heldOut());
        List<Cell> cells = Calibration.cells(c);
        for (Semantics s : List.of(Semantics.PROTOTYPE, Semantics.STANDARD)) {
            sb.append("\nMeans on the test seeds, `--semantics ").append(s.key()).append("` (target in brackets):\n\n| placement | ratio |");
            List<Calibration.Tested> ts = r.tests().stream().filter(t -> t.semantics() == s).toList();
            for (Calibration.Tested t : ts) {
                for (String col : columns) {
                    sb.append(' ').append(col).append(" ").append(t.candidate().label()).append(" |");
                }
            }
            sb.append("\n|---|---|").append("---|".repeat(columns.size() * ts.size())).append('\n');
            for (Cell cell : cells) {
                sb.append("| ").append(cell.placementLabel()).append(" | ").append(cell.ratio()).append(" |");
                for (Calibration.Tested t : ts) {
                    for (String col : columns) {
                        Double m = t.means().get(cell.placementLabel() + " " + cell.ratio() + " " + col);
                        String tgt = c.target().value(c.mapName(), cell.placementLabel(), cell.ratio().toString(), col)
                                .map(CalibrationReport::num).orElse("-");
                        sb.append(' ').append(m == null ? "-" : num(m)).append(" (").append(tgt).append(") |");
                    }
                }
                sb.append('\n');
            }
        }

        sb.append("\n## Ranking on the fitting seeds (best ").append(Math.min(LISTED, r.ranking().size())).append(" of ")
                .append(r.ranking().size()).append(")\n\n| rank | candidate | coarse gap | gap on all fitting seeds | what |\n|---|---|---|---|---|\n");
        int rank = 0;
        for (Calibration.Ranked k : r.ranking()) {
            rank++;
            if (rank <= LISTED || k.candidate().label().equals(Calibration.CURRENT)) {
                sb.append("| ").append(rank).append(" | ").append(k.candidate().label()).append(" | ").append(num(k.coarseGap()))
                        .append(" | ").append(Double.isNaN(k.fineGap()) ? "-" : num(k.fineGap())).append(" | ")
                        .append(k.candidate().description()).append(" |\n");
            }
        }
        if (!r.dropped().isEmpty()) {
            sb.append("\n").append(r.dropped().size()).append(" candidates dropped before any run (their rectangles cannot hold the agents)");
            int shown = 0;
            for (Map.Entry<String, String> e : r.dropped().entrySet()) {
                if (shown++ == 5) {
                    sb.append(", ...");
                    break;
                }
                sb.append(shown == 1 ? ": " : ", ").append(e.getKey());
            }
            sb.append(".\n");
        }
        return sb.toString();
    }

    static String num(double v) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%.1f", v);
    }

    private static String seeds(long[] s) {
        if (s.length == 0) {
            return "none";
        }
        boolean range = true;
        for (int i = 1; i < s.length; i++) {
            range &= s[i] == s[i - 1] + 1;
        }
        if (range && s.length > 2) {
            return s[0] + "-" + s[s.length - 1];
        }
        StringBuilder sb = new StringBuilder();
        for (long v : s) {
            sb.append(sb.length() == 0 ? "" : ",").append(v);
        }
        return sb.toString();
    }
}
