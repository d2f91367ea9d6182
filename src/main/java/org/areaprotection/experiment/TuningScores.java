package org.areaprotection.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The scoring half of a {@link Tuning}: reads the rows of the jobs just played back from a results file,
 * scores each setting on them, picks the best (exact integer comparison, ties to the first listed) and
 * compares the chosen setting with the default run by run.
 */
final class TuningScores {
    private TuningScores() {
    }

    /**
     * The score with the lowest mean; among equal means the first in the list. Means are compared as
     * exact fractions of the integer sums.
     */
    static Tuning.Score best(List<Tuning.Score> scores) {
        if (scores.isEmpty()) {
            throw new IllegalArgumentException("no scores");
        }
        Tuning.Score best = scores.get(0);
        for (Tuning.Score s : scores) {
            // s.arrived / s.runs < best.arrived / best.runs, cross-multiplied (runs > 0)
            if ((long) s.arrived() * best.runs() < (long) best.arrived() * s.runs()) {
                best = s;
            }
        }
        return best;
    }

    /** Compares the rows of two settings that share everything but the strategy column. */
    static Tuning.Paired paired(List<ResultsCsv.Row> rows, Tuning.Setting chosen, Tuning.Setting byDefault) {
        Map<String, Integer> baseline = new HashMap<>();
        for (ResultsCsv.Row r : rows) {
            if (r.strategy().equals(byDefault.label())) {
                baseline.put(runKey(r), r.arrived());
            }
        }
        int better = 0;
        int worse = 0;
        int equal = 0;
        List<Integer> diffs = new ArrayList<>();
        for (ResultsCsv.Row r : rows) {
            if (r.strategy().equals(chosen.label())) {
                Integer d = baseline.get(runKey(r));
                if (d == null) {
                    throw new IllegalStateException("no default run for " + r.key());
                }
                diffs.add(r.arrived() - d);
                int c = Integer.compare(r.arrived(), d);
                if (c < 0) {
                    better++;
                } else if (c > 0) {
                    worse++;
                } else {
                    equal++;
                }
            }
        }
        return new Tuning.Paired(better, worse, equal, CellStats.of(diffs));
    }

    /** The key of a row without its strategy column: the same run for another setting. */
    private static String runKey(ResultsCsv.Row r) {
        StringBuilder sb = new StringBuilder();
        for (Column c : Column.key()) {
            if (c != Column.STRATEGY) {
                sb.append(r.get(c)).append(',');
            }
        }
        return sb.toString();
    }

    /** The rows of the file that belong to the jobs, one per job. */
    static List<ResultsCsv.Row> rowsOf(List<Job> jobs, Path file) {
        Set<String> keys = new HashSet<>();
        for (Job j : jobs) {
            keys.add(j.key());
        }
        List<ResultsCsv.Row> rows = new ArrayList<>();
        for (ResultsCsv.Row r : ResultsCsv.readWithTimings(file)) {
            if (keys.remove(r.key())) {
                rows.add(r);
            }
        }
        if (!keys.isEmpty()) {
            throw new IllegalStateException(file + " lacks " + keys.size() + " of the runs just played, e.g. " + keys.iterator().next());
        }
        return rows;
    }

    static Tuning.Score score(Tuning.Setting s, List<ResultsCsv.Row> rows) {
        int n = 0;
        long arrived = 0;
        double allocationMs = 0;
        for (ResultsCsv.Row r : rows) {
            if (r.strategy().equals(s.label())) {
                n++;
                arrived += r.arrived();
                String ms = r.get(Column.ALLOCATION_MS);
                allocationMs += ms == null ? Double.NaN : Double.parseDouble(ms);
            }
        }
        return new Tuning.Score(s, n, arrived, n == 0 ? Double.NaN : allocationMs / n);
    }
}
