package org.areaprotection.experiment;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.stream.Collectors;
import org.areaprotection.InputException;
import org.areaprotection.sim.RunResult;

/**
 * The results tables of an experiment, one row per finished run: {@code runs.csv} with the key and result
 * columns, {@code timings.csv} beside it with the key and the wall times (see {@link Column}). Fields are
 * read by the header's names, never by position, so a file may hold its columns in another order or
 * columns this code does not know (written by a newer version: such a file reads, but is not rewritten).
 * No field contains a comma or a quote, so rows are plain comma-separated text.
 */
public final class ResultsCsv {
    /** The header of {@code runs.csv} this code writes for one-sided batches. */
    public static final String HEADER = header(Column.table(Column.Role.RESULT), false);
    /** The header of {@code timings.csv} of one-sided batches. */
    public static final String TIMINGS_HEADER = header(Column.table(Column.Role.TIMING), false);
    /** The header of {@code runs.csv} of two-sided batches: {@link #HEADER} and {@code attacker_strategy}. */
    public static final String TWO_SIDED_HEADER = header(Column.table(Column.Role.RESULT), true);
    static final String TWO_SIDED_TIMINGS_HEADER = header(Column.table(Column.Role.TIMING), true);
    /** The header of layout 1, whose runs.csv held the timing columns too. */
    static final String LAYOUT_1_HEADER = "map,placement,ratio,attackers,defenders,strategy,seed,steps,arrived,"
            + "distance_sum,captured_steps,allocation_ms,simulation_ms,arrival_steps";

    /** A row: its fields by column (absent ones are null). Immutable. */
    public static final class Row {
        private final String[] values;
        private final String key;

        private Row(String[] values) {
            this.values = values;
            StringBuilder k = new StringBuilder();
            for (Column c : Column.key()) {
                if (c.optional() && values[c.ordinal()] == null) {
                    continue; // a one-sided row: its key is that of before
                }
                if (k.length() > 0) {
                    k.append(',');
                }
                k.append(values[c.ordinal()]);
            }
            this.key = k.toString();
        }

        /** The row of a finished job, results and timings. */
        public static Row of(Job job, RunResult result) {
            String[] v = new String[Column.values().length];
            for (Column c : Column.values()) {
                v[c.ordinal()] = c.valueOf(job, result);
            }
            return new Row(v);
        }

        /**
         * A row from its fields, e.g. for tests.
         *
         * @throws IllegalArgumentException when a key column is missing or a field is not valid for its column
         */
        public static Row of(Map<Column, String> fields) {
            String[] v = new String[Column.values().length];
            for (Map.Entry<Column, String> e : fields.entrySet()) {
                String problem = e.getKey().problem(e.getValue());
                if (problem != null) {
                    throw new IllegalArgumentException(e.getKey().header() + " '" + e.getValue() + "': expected " + problem);
                }
                v[e.getKey().ordinal()] = e.getValue();
            }
            for (Column c : Column.key()) {
                if (v[c.ordinal()] == null && !c.optional()) {
                    throw new IllegalArgumentException("no " + c.header());
                }
            }
            return new Row(v);
        }

        /** The key columns joined by commas: what identifies the run. */
        public String key() {
            return key;
        }

        /** The field of a column, or null when the file had no such column. */
        public String get(Column c) {
            return values[c.ordinal()];
        }

        /** A whole-number column's value. @throws IllegalStateException when the column is absent */
        public long number(Column c) {
            String v = values[c.ordinal()];
            if (v == null) {
                throw new IllegalStateException("row " + key + " has no " + c.header());
            }
            return Long.parseLong(v);
        }

        public String strategy() {
            return get(Column.STRATEGY);
        }

        public int arrived() {
            return (int) number(Column.ARRIVED);
        }

        /** Whether the row carries both wall times. */
        public boolean hasTimings() {
            return Column.table(Column.Role.TIMING).stream().filter(c -> c.role() == Column.Role.TIMING)
                    .allMatch(c -> values[c.ordinal()] != null);
        }

        /** The row as a line of {@code runs.csv} (no newline); absent later columns are empty. */
        public String text() {
            return line(Column.table(Column.Role.RESULT));
        }

        /** The row as a line of {@code timings.csv}. */
        String timingsText() {
            return line(Column.table(Column.Role.TIMING));
        }

        /** The same run with the same results (wall times are not compared). */
        public boolean sameResults(Row other) {
            return text().equals(other.text());
        }

        /** A copy with the wall times of {@code timings} (a row of the same key). */
        Row withTimings(Row timings) {
            String[] v = values.clone();
            for (Column c : Column.table(Column.Role.TIMING)) {
                v[c.ordinal()] = timings.values[c.ordinal()];
            }
            return new Row(v);
        }

        /** Whether the row is of a two-sided run (it has an attacker strategy). */
        public boolean twoSided() {
            return values[Column.ATTACKER_STRATEGY.ordinal()] != null;
        }

        /** The attackers' strategy: the column's value, {@code fixed} for one-sided rows. */
        public String attackerStrategy() {
            String v = values[Column.ATTACKER_STRATEGY.ordinal()];
            return v == null ? "fixed" : v;
        }

        private String line(List<Column> columns) {
            return columns.stream().filter(c -> !(c.optional() && values[c.ordinal()] == null))
                    .map(c -> Objects.requireNonNullElse(values[c.ordinal()], "")).collect(Collectors.joining(","));
        }

        @Override
        public String toString() {
            return text();
        }
    }

    /**
     * What a results file holds.
     *
     * @param rows      the complete rows
     * @param unknown   header names this code does not know (a newer version's columns)
     * @param layout1   whether the header is of layout 1 (timings inside runs.csv)
     * @param tornTail  the text after the last newline (a row or header cut short by a kill), empty if none
     * @param complete  length in bytes of the complete lines
     */
    record Contents(List<Row> rows, List<String> unknown, boolean layout1, String tornTail, long complete) {
        boolean hasHeader() {
            return complete > 0;
        }
    }

    /**
     * The canonical order of rows: key fields left to right, numbers (and the parts of ratios such as
     * {@code 1:10}) compared as numbers, other text as text.
     */
    public static final Comparator<Row> ORDER = (a, b) -> {
        for (Column c : Column.key()) {
            int d = compareField(a.get(c), b.get(c));
            if (d != 0) {
                return d;
            }
        }
        return 0;
    };

    private ResultsCsv() {
    }

    private static String header(List<Column> columns, boolean twoSided) {
        return columns.stream().filter(c -> twoSided || !c.optional()).map(Column::header).collect(Collectors.joining(","));
    }

    /** The header of a table ({@link Column.Role#RESULT} or {@link Column.Role#TIMING}) of a one- or two-sided batch. */
    static String header(Column.Role table, boolean twoSided) {
        if (table == Column.Role.RESULT) {
            return twoSided ? TWO_SIDED_HEADER : HEADER;
        }
        return twoSided ? TWO_SIDED_TIMINGS_HEADER : TIMINGS_HEADER;
    }

    private static int compareField(String x, String y) {
        if (x == null || y == null) {
            return x == null ? (y == null ? 0 : -1) : 1;
        }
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

    /** The key columns of a job, as {@link Row#key()} gives them for its row. */
    static String key(Job job) {
        return Column.key().stream().map(c -> c.valueOf(job, null)).filter(java.util.Objects::nonNull).collect(Collectors.joining(","));
    }

    /** The row of a finished job as a line of {@code runs.csv}, without newline. */
    public static String format(Job job, RunResult r) {
        return Row.of(job, r).text();
    }

    /**
     * Reads the rows of a {@code runs.csv}. A last line without its newline (a run killed mid-write) is
     * ignored, as is a missing file.
     *
     * @throws InputException on a header that is not a results header or a malformed complete row, naming
     *                        file and line
     */
    public static List<Row> read(Path file) {
        return Files.exists(file) ? parse(file, Column.Role.RESULT).rows() : List.of();
    }

    /**
     * The rows of {@code runs.csv} with the wall times of {@code timings.csv} beside it where it has them
     * (a file of layout 1 carries its own).
     */
    public static List<Row> readWithTimings(Path runs) {
        List<Row> rows = read(runs);
        Path timings = runs.resolveSibling(ExperimentRunner.TIMINGS_FILE);
        if (!Files.exists(timings)) {
            return rows;
        }
        Map<String, Row> byKey = new java.util.HashMap<>();
        for (Row t : parse(timings, Column.Role.TIMING).rows()) {
            byKey.put(t.key(), t);
        }
        List<Row> out = new ArrayList<>(rows.size());
        for (Row r : rows) {
            Row t = byKey.get(r.key());
            out.add(t != null && !r.hasTimings() ? r.withTimings(t) : r);
        }
        return out;
    }

    /**
     * Parses a results file of a table ({@link Column.Role#RESULT} for runs.csv, {@link Column.Role#TIMING}
     * for timings.csv) without changing it.
     *
     * @throws InputException when the file cannot be read, its first line is not (the start of) a header
     *                        of that table, or a complete row is malformed
     */
    static Contents parse(Path file, Column.Role table) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
        String text = new String(bytes, StandardCharsets.UTF_8);
        int end = text.lastIndexOf('\n');
        String torn = text.substring(end + 1);
        long complete = 0;
        for (int i = bytes.length; i > 0; i--) {
            if (bytes[i - 1] == '\n') {
                complete = i;
                break;
            }
        }
        String expected = table == Column.Role.RESULT ? HEADER : TIMINGS_HEADER;
        if (end < 0) {
            // not even the header is complete: only a header cut short is a results file
            if (!expected.startsWith(torn) && !header(table, true).startsWith(torn)
                    && !(table == Column.Role.RESULT && LAYOUT_1_HEADER.startsWith(torn))) {
                throw InputException.at(file.toString(), 1, 1, "not a results file: expected the header " + expected);
            }
            return new Contents(List.of(), List.of(), false, torn, 0);
        }
        String[] lines = text.substring(0, end).split("\n", -1);
        String[] names = lines[0].split(",", -1);
        Column[] columns = new Column[names.length];
        List<String> unknown = new ArrayList<>();
        boolean layout1 = false;
        boolean[] seen = new boolean[Column.values().length];
        for (int i = 0; i < names.length; i++) {
            Column c = Column.named(names[i]);
            if (c == null) {
                unknown.add(names[i]);
                continue;
            }
            if (seen[c.ordinal()]) {
                throw InputException.at(file.toString(), 1, 1, "not a results file: column " + c.header() + " appears twice");
            }
            seen[c.ordinal()] = true;
            if (c.role() != Column.Role.KEY && c.role() != table) {
                if (table == Column.Role.RESULT && c.role() == Column.Role.TIMING) {
                    layout1 = true;
                } else {
                    throw InputException.at(file.toString(), 1, 1, "not a timings file: it has the column " + c.header());
                }
            }
            columns[i] = c;
        }
        for (Column c : Column.table(table)) {
            if (c.since() == 1 && !seen[c.ordinal()]) {
                throw InputException.at(file.toString(), 1, 1, "not a results file: no column " + c.header()
                        + " (expected the header " + expected + ")");
            }
        }
        List<Row> rows = new ArrayList<>(lines.length - 1);
        for (int i = 1; i < lines.length; i++) {
            String[] f = lines[i].split(",", -1);
            if (f.length != names.length) {
                throw InputException.at(file.toString(), i + 1, 0, "row has " + f.length + " fields, the header " + names.length);
            }
            String[] v = new String[Column.values().length];
            for (int j = 0; j < f.length; j++) {
                Column c = columns[j];
                if (c == null || (f[j].isEmpty() && c.since() > 1)) {
                    continue; // a column this code does not know, or a later column the row predates
                }
                String problem = c.problem(f[j]);
                if (problem != null) {
                    throw InputException.at(file.toString(), i + 1, 0, c.header() + " '" + abbreviate(f[j]) + "': expected " + problem);
                }
                v[c.ordinal()] = f[j];
            }
            rows.add(new Row(v));
        }
        return new Contents(List.copyOf(rows), List.copyOf(unknown), layout1, torn, complete);
    }

    private static String abbreviate(String s) {
        String t = s.length() > 40 ? s.substring(0, 40) + "..." : s;
        StringBuilder sb = new StringBuilder();
        for (char ch : t.toCharArray()) {
            sb.append(ch < 0x20 || ch == 0x7f ? '?' : ch);
        }
        return sb.toString();
    }

    /** The lines of a table (header first, newline-terminated) holding the rows in the given order. */
    static String text(Column.Role table, List<Row> rows) {
        boolean twoSided = rows.stream().anyMatch(Row::twoSided);
        StringBuilder sb = new StringBuilder(header(table, twoSided)).append('\n');
        for (Row r : rows) {
            if (table == Column.Role.RESULT) {
                sb.append(r.text()).append('\n');
            } else if (r.hasTimings()) {
                sb.append(r.timingsText()).append('\n');
            }
        }
        return sb.toString();
    }
}
