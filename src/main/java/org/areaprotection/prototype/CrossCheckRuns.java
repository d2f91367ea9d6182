package org.areaprotection.prototype;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;

/**
 * The prototype's own results of a cross-check folder: {@code prototype-runs.csv} with columns
 * {@code instance,strategy,arrived,rounds,seconds,arrived_per_round}, one row per instance and strategy
 * ({@code RND}, {@code GRD} or {@code SIM}); the last column holds the per-round counts, space
 * separated, or, with the numeric columns empty, the prototype's failure in words.
 */
public final class CrossCheckRuns {
    /** The strategies the prototype has, with the project's registry names. */
    public static final List<String> PROTOTYPE_NAMES = List.of("RND", "GRD", "SIM");
    public static final List<String> REGISTRY_NAMES = List.of("random", "greedy", "bottleneck");

    /**
     * One prototype run.
     *
     * @param perRound the count after each round it played (it stops when all arrived); empty on failure
     * @param failure  what went wrong, or null
     * @param seconds  its wall time, NaN on failure
     */
    public record Row(String instance, String strategy, int[] perRound, String failure, double seconds) {
        /** The count after round t (1-based); rounds after the prototype stopped repeat the last count. */
        public int after(int t) {
            return perRound.length == 0 ? 0 : perRound[Math.min(t, perRound.length) - 1];
        }

        /** The project's registry name of this strategy. */
        public String registryName() {
            return REGISTRY_NAMES.get(PROTOTYPE_NAMES.indexOf(strategy));
        }
    }

    private CrossCheckRuns() {
    }

    /**
     * Reads the file.
     *
     * @throws InputException naming file and line of the first malformed row
     */
    public static List<Row> read(Path csv) {
        List<String> lines;
        try {
            lines = Files.readAllLines(csv, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new InputException(csv + ": no such file");
        } catch (IOException e) {
            throw new InputException(csv + ": cannot read (" + e.getMessage() + ")");
        }
        if (lines.isEmpty() || !lines.get(0).trim().equals("instance,strategy,arrived,rounds,seconds,arrived_per_round")) {
            throw new InputException(csv + ":1: expected the header instance,strategy,arrived,rounds,seconds,arrived_per_round");
        }
        List<Row> rows = new ArrayList<>();
        for (int i = 1; i < lines.size(); i++) {
            String line = lines.get(i).trim();
            if (line.isEmpty()) {
                continue;
            }
            String where = csv + ":" + (i + 1);
            String[] f = line.split(",", 6);
            if (f.length != 6) {
                throw new InputException(where + ": " + f.length + " fields, expected 6");
            }
            if (!PROTOTYPE_NAMES.contains(f[1])) {
                throw new InputException(where + ": unknown strategy '" + f[1] + "' (known: RND, GRD, SIM)");
            }
            if (f[0].isBlank()) {
                throw new InputException(where + ": empty instance name");
            }
            if (f[2].isBlank()) {
                if (f[5].isBlank()) {
                    throw new InputException(where + ": neither counts nor a failure");
                }
                rows.add(new Row(f[0], f[1], new int[0], f[5].trim(), Double.NaN));
                continue;
            }
            String[] counts = f[5].trim().split("\\s+");
            int[] perRound = new int[counts.length];
            try {
                for (int k = 0; k < counts.length; k++) {
                    perRound[k] = Integer.parseInt(counts[k]);
                }
                int arrived = Integer.parseInt(f[2].trim());
                int rounds = Integer.parseInt(f[3].trim());
                if (rounds != perRound.length || arrived != perRound[perRound.length - 1]) {
                    throw new InputException(where + ": " + perRound.length + " counts ending in " + perRound[perRound.length - 1]
                            + " but rounds=" + rounds + ", arrived=" + arrived);
                }
                rows.add(new Row(f[0], f[1], perRound, null, Double.parseDouble(f[4].trim())));
            } catch (NumberFormatException e) {
                throw new InputException(where + ": not a number (" + e.getMessage() + ")");
            }
        }
        return rows;
    }
}
