package org.areaprotection.calibration;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import org.areaprotection.InputException;
import org.areaprotection.scenario.Ratio;
import org.areaprotection.scenario.Scenario;

/**
 * Target numbers for a calibration: a CSV in the layout of the paper's tables ({@code map,placement,ratio}
 * then one column per strategy, a mean number of arrivals in each field). A column is named either by the
 * paper ({@code RND}, {@code GRD}, {@code SIM}: our {@code random}, {@code greedy}, {@code bottleneck}) or
 * by a strategy's registry name. The paper's own table ships in the jar and is the default.
 *
 * <p>Checked when read: the header, one number per field, no cell twice; {@link #requireCells} checks that
 * every row names a cell (map, placement, ratio) of the scenario.
 */
public final class TargetTable {
    /** The paper's Tables 1-4 in the jar (the report package's copy of paper/tables.csv). */
    static final String PAPER_RESOURCE = "/org/areaprotection/report/paper-tables.csv";
    private static final Map<String, String> STRATEGY_OF = Map.of("RND", "random", "GRD", "greedy", "SIM", "bottleneck");

    /** One row: the cell, the line it came from, its numbers by column name as written. */
    record Row(String map, String placement, String ratio, int line, Map<String, Double> values) {
    }

    private final String source;
    private final List<String> columns;
    private final List<Row> rows;

    private TargetTable(String source, List<String> columns, List<Row> rows) {
        this.source = source;
        this.columns = List.copyOf(columns);
        this.rows = List.copyOf(rows);
    }

    /** The paper's tables, as shipped. */
    public static TargetTable paper() {
        try (InputStream in = TargetTable.class.getResourceAsStream(PAPER_RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("missing resource " + PAPER_RESOURCE);
            }
            return parse("paper-tables.csv", new String(in.readAllBytes(), StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new IllegalStateException("cannot read " + PAPER_RESOURCE, e);
        }
    }

    /** Reads a target CSV. @throws InputException naming the file and line of the first problem */
    public static TargetTable load(Path file) {
        try {
            return parse(file.toString(), Files.readString(file, StandardCharsets.UTF_8));
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
    }

    /** Parses target CSV text. @throws InputException naming {@code source} and the line */
    public static TargetTable parse(String source, String text) {
        List<String> lines = text.lines().toList();
        if (lines.isEmpty()) {
            throw new InputException(source + ": empty; expected a header map,placement,ratio,COLUMN...");
        }
        String[] header = lines.get(0).trim().split(",", -1);
        if (header.length < 4 || !header[0].equals("map") || !header[1].equals("placement") || !header[2].equals("ratio")) {
            throw InputException.at(source, 1, 0, "expected the header map,placement,ratio followed by strategy columns (e.g. RND,GRD,SIM)");
        }
        List<String> columns = new ArrayList<>();
        for (int c = 3; c < header.length; c++) {
            String name = header[c].trim();
            if (name.isEmpty() || columns.contains(name)) {
                throw InputException.at(source, 1, 0, "column " + (c + 1) + " is " + (name.isEmpty() ? "empty" : "repeated: " + name));
            }
            columns.add(name);
        }
        List<Row> rows = new ArrayList<>();
        java.util.Set<String> seen = new java.util.HashSet<>();
        for (int i = 1; i < lines.size(); i++) {
            String line = lines.get(i).trim();
            if (line.isEmpty()) {
                continue;
            }
            String[] f = line.split(",", -1);
            if (f.length != header.length) {
                throw InputException.at(source, i + 1, 0, f.length + " fields, the header has " + header.length);
            }
            String cell = f[0].trim() + "," + f[1].trim() + "," + f[2].trim();
            if (!seen.add(cell)) {
                throw InputException.at(source, i + 1, 0, "cell " + cell + " given twice");
            }
            Map<String, Double> values = new LinkedHashMap<>();
            for (int c = 3; c < f.length; c++) {
                String v = f[c].trim();
                if (v.isEmpty()) {
                    continue; // no target for this column in this cell
                }
                double d;
                try {
                    d = Double.parseDouble(v);
                } catch (NumberFormatException e) {
                    throw InputException.at(source, i + 1, 0, columns.get(c - 3) + " '" + v + "' is not a number");
                }
                if (!Double.isFinite(d) || d < 0) {
                    throw InputException.at(source, i + 1, 0, columns.get(c - 3) + " '" + v + "' is not a non-negative number");
                }
                values.put(columns.get(c - 3), d);
            }
            rows.add(new Row(f[0].trim(), f[1].trim(), f[2].trim(), i + 1, values));
        }
        return new TargetTable(source, columns, rows);
    }

    /** The registry name of the strategy a column stands for: RND, GRD, SIM as the paper, else itself. */
    public static String strategyOf(String column) {
        return STRATEGY_OF.getOrDefault(column, column);
    }

    /** Where the table came from, for messages and the report. */
    public String source() {
        return source;
    }

    /** The strategy columns, in header order. */
    public List<String> columns() {
        return columns;
    }

    /**
     * Checks that every row names a cell of the scenario: a map it lists, one of its placements and ratios.
     *
     * @throws InputException naming the file and line of the first row that does not
     */
    public void requireCells(Scenario scenario) {
        for (Row r : rows) {
            boolean known = scenario.mapNames().contains(r.map()) && scenario.placementLabels().contains(r.placement())
                    && scenario.ratios().stream().anyMatch(q -> q.toString().equals(r.ratio()));
            if (!known) {
                throw InputException.at(source, r.line(), 0, "cell " + r.map() + "," + r.placement() + "," + r.ratio()
                        + " is not in scenario " + scenario.name() + " (maps " + String.join(" ", scenario.mapNames())
                        + "; placements " + String.join(" ", scenario.placementLabels()) + "; ratios "
                        + String.join(" ", scenario.ratios().stream().map(Ratio::toString).toList()) + ")");
            }
        }
    }

    /** The target for (map, placement, ratio, column), if the table has one. */
    public Optional<Double> value(String map, String placement, String ratio, String column) {
        Objects.requireNonNull(column, "column");
        for (Row r : rows) {
            if (r.map().equals(map) && r.placement().equals(placement) && r.ratio().equals(ratio)) {
                return Optional.ofNullable(r.values().get(column));
            }
        }
        return Optional.empty();
    }
}
