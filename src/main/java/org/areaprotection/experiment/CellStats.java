package org.areaprotection.experiment;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Mean, sample standard deviation and 95% confidence half-width of arrivals over the seeds of a cell
 * (map, placement, ratio, strategy).
 */
public record CellStats(int n, double mean, double sd) {
    /** Half-width of the 95% interval of the mean (Student t for the small samples used here). */
    public double ci95() {
        if (n < 2) {
            return Double.NaN;
        }
        return tQuantile975(n - 1) * sd / Math.sqrt(n);
    }

    public static CellStats of(List<Integer> values) {
        int n = values.size();
        double sum = 0;
        for (int v : values) {
            sum += v;
        }
        double mean = n == 0 ? Double.NaN : sum / n;
        double ss = 0;
        for (int v : values) {
            ss += (v - mean) * (v - mean);
        }
        double sd = n < 2 ? 0 : Math.sqrt(ss / (n - 1));
        return new CellStats(n, mean, sd);
    }

    /** Groups rows by (map, placement, ratio, strategy), in first-seen order. */
    public static Map<String, CellStats> byCell(List<ResultsCsv.Row> rows) {
        Map<String, List<Integer>> groups = new LinkedHashMap<>();
        for (ResultsCsv.Row r : rows) {
            groups.computeIfAbsent(cellKey(r.get(Column.MAP), r.get(Column.PLACEMENT), r.get(Column.RATIO), r.strategy()), k -> new ArrayList<>()).add(r.arrived());
        }
        Map<String, CellStats> out = new LinkedHashMap<>();
        groups.forEach((k, v) -> out.put(k, of(v)));
        return out;
    }

    public static String cellKey(String map, String placement, String ratio, String strategy) {
        return map + "|" + placement + "|" + ratio + "|" + strategy;
    }

    private static double tQuantile975(int df) {
        double[] table = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
            2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086};
        return df <= table.length ? table[df - 1] : 1.96 + 2.4 / df;
    }
}
