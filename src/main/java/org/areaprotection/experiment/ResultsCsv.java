package org.areaprotection.experiment;

import org.areaprotection.TextFiles;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.areaprotection.InputException;
import org.areaprotection.sim.RunResult;

/**
 * The results table of an experiment, one row per finished run, with the fixed header {@link #HEADER}:
 *
 * <ul>
 * <li>{@code map, placement, ratio, attackers, defenders, strategy, seed, steps}: what ran (the key);
 * <li>{@code arrived}: attackers on their targets after step T (the score, lower is better);
 * <li>{@code distance_sum}: objective 3, the sum of static-map distances from the attackers' final cells
 *     to their targets;
 * <li>{@code captured_steps}: objective 4, the steps attackers spent on captured targets;
 * <li>{@code allocation_ms}, {@code simulation_ms}: wall times, the only columns that differ between
 *     reruns;
 * <li>{@code arrival_steps}: the steps at which attackers arrived, ascending, separated by spaces (the
 *     curves over time come from it).
 * </ul>
 * No field contains a comma or a quote, so rows are plain comma-separated text.
 */
public final class ResultsCsv {
    public static final String HEADER = "map,placement,ratio,attackers,defenders,strategy,seed,steps,arrived,"
            + "distance_sum,captured_steps,allocation_ms,simulation_ms,arrival_steps";
    static final int KEY_COLUMNS = 8;
    static final int COLUMNS = 14;
    /** Index of the first timing column; rows compared without timings drop columns 11 and 12. */
    static final int ALLOCATION_MS = 11;
    static final int SIMULATION_MS = 12;

    /** A parsed row: its key and its whole text (no newline). */
    public record Row(String key, String[] fields, String text) {
        public String field(int i) {
            return fields[i];
        }

        public int arrived() {
            return Integer.parseInt(fields[8]);
        }

        /** The row without its two timing columns: equal for every rerun of the same job. */
        public String withoutTimings() {
            StringBuilder sb = new StringBuilder();
            for (int i = 0; i < fields.length; i++) {
                if (i == ALLOCATION_MS || i == SIMULATION_MS) {
                    continue;
                }
                if (sb.length() > 0) {
                    sb.append(',');
                }
                sb.append(fields[i]);
            }
            return sb.toString();
        }
    }

    /**
     * The canonical order of rows: key fields left to right, numbers (and the parts of ratios such as
     * {@code 1:10}) compared as numbers, other text as text.
     */
    public static final java.util.Comparator<Row> ORDER = (a, b) -> {
        for (int i = 0; i < KEY_COLUMNS; i++) {
            int c = compareField(a.fields()[i], b.fields()[i]);
            if (c != 0) {
                return c;
            }
        }
        return 0;
    };

    private ResultsCsv() {
    }

    private static int compareField(String x, String y) {
        String[] xs = x.split(":", -1);
        String[] ys = y.split(":", -1);
        for (int i = 0; i < Math.min(xs.length, ys.length); i++) {
            int c = compareAtom(xs[i], ys[i]);
            if (c != 0) {
                return c;
            }
        }
        return Integer.compare(xs.length, ys.length);
    }

    private static int compareAtom(String x, String y) {
        boolean nx = isNumber(x);
        boolean ny = isNumber(y);
        if (nx && ny) {
            return Double.compare(Double.parseDouble(x), Double.parseDouble(y));
        }
        if (nx != ny) {
            return nx ? -1 : 1;
        }
        return x.compareTo(y);
    }

    private static boolean isNumber(String s) {
        return !s.isEmpty() && s.matches("-?\\d+(\\.\\d+)?");
    }

    static String key(String map, String placement, String ratio, int attackers, int defenders, String strategy,
            long seed, int steps) {
        return map + "," + placement + "," + ratio + "," + attackers + "," + defenders + "," + strategy + "," + seed + "," + steps;
    }

    /** The row of a finished job, without newline. */
    public static String format(Job job, RunResult r) {
        int[] steps = r.arrivalStep().clone();
        java.util.Arrays.sort(steps);
        StringBuilder arrivals = new StringBuilder();
        for (int s : steps) {
            if (s > 0) {
                if (arrivals.length() > 0) {
                    arrivals.append(' ');
                }
                arrivals.append(s);
            }
        }
        return job.key() + "," + r.arrived() + "," + r.finalDistanceSum() + "," + r.capturedSteps() + ","
                + String.format(Locale.ROOT, "%.3f,%.3f", r.allocationNanos() / 1e6, r.simulationNanos() / 1e6) + ","
                + arrivals;
    }

    /**
     * Reads the rows of a results file. A last line without its newline (a run killed mid-write) is
     * ignored, as is a missing file.
     *
     * @throws InputException on a wrong header or a malformed complete row, naming file and line
     */
    public static List<Row> read(Path file) {
        List<Row> rows = new ArrayList<>();
        if (!Files.exists(file)) {
            return rows;
        }
        String text = TextFiles.read(file, StandardCharsets.UTF_8);
        if (text.isEmpty()) {
            return rows;
        }
        int end = text.lastIndexOf('\n');
        if (end < 0) {
            return rows; // not even the header is complete
        }
        String[] lines = text.substring(0, end).split("\n", -1);
        if (!lines[0].equals(HEADER)) {
            throw InputException.at(file.toString(), 1, 1, "not a results file: expected the header " + HEADER);
        }
        for (int i = 1; i < lines.length; i++) {
            String line = lines[i];
            String[] f = line.split(",", -1);
            if (f.length != COLUMNS) {
                throw InputException.at(file.toString(), i + 1, 0, "row has " + f.length + " fields, expected " + COLUMNS);
            }
            rows.add(new Row(String.join(",", java.util.Arrays.copyOf(f, KEY_COLUMNS)), f, line));
        }
        return rows;
    }

    /** Length in bytes of the complete lines of a file (where a torn last line starts). */
    static long completeLength(Path file) throws IOException {
        if (!Files.exists(file)) {
            return 0;
        }
        byte[] bytes = Files.readAllBytes(file);
        int i = bytes.length;
        while (i > 0 && bytes[i - 1] != '\n') {
            i--;
        }
        return i;
    }
}
