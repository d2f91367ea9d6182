package org.areaprotection.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.Column;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.render.LineChart;

/** The paper's figures from result rows: the empty-map sweeps and the single-instance curve. */
final class Figures {
    private Figures() {
    }

    /** The distance D of a sweep placement label {@code name@D}, or -1. */
    static int distanceOf(String placementLabel) {
        int at = placementLabel.lastIndexOf('@');
        if (at < 0) {
            return -1;
        }
        try {
            return Integer.parseInt(placementLabel.substring(at + 1));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /**
     * Mean arrivals against the sweep distance, one line per strategy (in {@code strategies} order),
     * with a band of one standard deviation.
     */
    public static String sweep(List<ResultsCsv.Row> rows, List<String> strategies, String title, String xLabel) {
        LineChart chart = new LineChart(title, xLabel, "attackers arrived (mean over seeds)");
        for (String s : strategies) {
            TreeMap<Integer, List<Integer>> byDistance = new TreeMap<>();
            for (ResultsCsv.Row r : rows) {
                int d = distanceOf(r.get(Column.PLACEMENT));
                if (d >= 0 && r.strategy().equals(s)) {
                    byDistance.computeIfAbsent(d, k -> new ArrayList<>()).add(r.arrived());
                }
            }
            if (byDistance.isEmpty()) {
                continue;
            }
            double[] x = new double[byDistance.size()];
            double[] y = new double[x.length];
            double[] e = new double[x.length];
            int i = 0;
            for (Map.Entry<Integer, List<Integer>> en : byDistance.entrySet()) {
                CellStats c = CellStats.of(en.getValue());
                x[i] = en.getKey();
                y[i] = c.mean();
                e[i] = c.sd();
                i++;
            }
            chart.add(new LineChart.Series(s, x, y, e));
        }
        return chart.yRange(0, 100).toSvg();
    }

    /** Arrived attackers against time, one line per strategy, from each row's arrival steps (mean over rows). */
    public static String overTime(List<ResultsCsv.Row> rows, List<String> strategies, String title) {
        return overTime(rows, strategies, title, ResultsCsv.Row::strategy);
    }

    /**
     * Arrived attackers against time, one line per value of {@code seriesOf} (in {@code names} order, e.g.
     * the defence or the attackers' strategy), from each row's arrival steps (mean over rows).
     */
    static String overTime(List<ResultsCsv.Row> rows, List<String> names, String title,
            java.util.function.Function<ResultsCsv.Row, String> seriesOf) {
        LineChart chart = new LineChart(title, "step", "attackers arrived");
        Map<String, List<ResultsCsv.Row>> byStrategy = new LinkedHashMap<>();
        for (String s : names) {
            for (ResultsCsv.Row r : rows) {
                if (seriesOf.apply(r).equals(s)) {
                    byStrategy.computeIfAbsent(s, k -> new ArrayList<>()).add(r);
                }
            }
        }
        int maxAttackers = 1;
        for (Map.Entry<String, List<ResultsCsv.Row>> en : byStrategy.entrySet()) {
            int steps = (int) en.getValue().get(0).number(Column.STEPS);
            double[] x = new double[steps + 1];
            double[] y = new double[steps + 1];
            for (ResultsCsv.Row r : en.getValue()) {
                maxAttackers = Math.max(maxAttackers, (int) r.number(Column.ATTACKERS));
                String arrivals = r.get(Column.ARRIVAL_STEPS).trim();
                int[] count = new int[steps + 2];
                if (!arrivals.isEmpty()) {
                    for (String a : arrivals.split(" ")) {
                        count[Integer.parseInt(a)]++;
                    }
                }
                int running = 0;
                for (int t = 0; t <= steps; t++) {
                    running += count[t];
                    y[t] += running;
                }
            }
            for (int t = 0; t <= steps; t++) {
                x[t] = t;
                y[t] /= en.getValue().size();
            }
            chart.add(new LineChart.Series(en.getKey(), x, y, null));
        }
        return chart.yRange(0, maxAttackers).toSvg();
    }
}
