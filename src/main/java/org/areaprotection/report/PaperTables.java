package org.areaprotection.report;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;

/**
 * The paper's Tables 1-4 (mean arrivals of 100 attackers within 150 steps over 10 seeds), shipped in the
 * jar from the team's copy of {@code paper/tables.csv}. Columns RND, GRD and SIM are our
 * {@code random}, {@code greedy} and {@code bottleneck}.
 */
final class PaperTables {
    private static final String RESOURCE = "paper-tables.csv";
    private static final Map<String, String> COLUMN_OF = Map.of("random", "RND", "greedy", "GRD", "bottleneck", "SIM");
    private final Map<String, Double> values = new HashMap<>();

    private PaperTables() {
    }

    /** The tables shipped with the jar. */
    public static PaperTables load() {
        PaperTables t = new PaperTables();
        try (InputStream in = PaperTables.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("missing resource " + RESOURCE);
            }
            String[] lines = new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n");
            String[] header = lines[0].trim().split(",");
            for (int i = 1; i < lines.length; i++) {
                String[] f = lines[i].trim().split(",");
                if (f.length != header.length) {
                    continue;
                }
                for (int c = 3; c < f.length; c++) {
                    t.values.put(f[0] + "," + f[1] + "," + f[2] + "," + header[c], Double.parseDouble(f[c]));
                }
            }
        } catch (IOException e) {
            throw new IllegalStateException("cannot read " + RESOURCE, e);
        }
        return t;
    }

    /** The paper's column name for one of our strategies, if the paper has it. */
    public static Optional<String> paperColumn(String strategy) {
        return Optional.ofNullable(COLUMN_OF.get(strategy));
    }

    /** The paper's mean for (map, placement, ratio, our strategy name), if it reported one. */
    public Optional<Double> value(String map, String placement, String ratio, String strategy) {
        return paperColumn(strategy).map(col -> values.get(map + "," + placement + "," + ratio + "," + col));
    }
}
