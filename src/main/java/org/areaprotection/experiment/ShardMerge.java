package org.areaprotection.experiment;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeSet;
import org.areaprotection.InputException;

/**
 * {@code merge}: joins the results of the shards of one batch ({@code experiment --shard i/n}) into one
 * folder, after checking every input and the output, so that a refused merge writes nothing.
 */
public final class ShardMerge {
    private ShardMerge() {
    }

    /** What a merge wrote, and the shards it did not find (empty unless merged with {@code partial}). */
    public record Merged(Path file, int rows, List<Integer> missingShards, int shardCount, boolean recorded) {
    }

    /**
     * Joins the {@code runs.csv} of several folders (shards) into {@code outDir/runs.csv} (and their
     * {@code timings.csv} into {@code outDir/timings.csv}), in the canonical order, so merged shards equal
     * the unsharded result. Everything is checked before anything is written: each input must be a
     * complete results file (a header, no torn last line, valid fields), the shards' batch records must
     * describe one batch, and every shard {@code 1..n} must be there unless {@code partial}. A run present
     * twice must agree (timings aside). Inputs of layout 1 (no records) are merged only among themselves,
     * without the shard check.
     *
     * @throws InputException when {@code outDir/runs.csv} exists (nothing is replaced), or an input fails a check
     */
    public static Merged merge(List<Path> dirs, Path outDir, boolean partial) {
        Objects.requireNonNull(dirs, "dirs");
        Objects.requireNonNull(outDir, "outDir");
        Path target = outDir.resolve(ExperimentRunner.RUNS_FILE);
        if (Files.exists(target)) {
            throw new InputException(target + " exists: merge writes a new file; remove it or choose another --out");
        }
        Map<String, ResultsCsv.Row> byKey = new HashMap<>();
        List<ResultsCsv.Row> order = new ArrayList<>();
        List<ResultsCsv.Row> timings = new ArrayList<>();
        Batch first = null;
        Path firstFile = null;
        Path unrecorded = null;
        TreeSet<Integer> shards = new java.util.TreeSet<>();
        for (Path d : dirs) {
            Path f = Files.isDirectory(d) ? d.resolve(ExperimentRunner.RUNS_FILE) : d;
            if (!Files.isRegularFile(f)) {
                throw new InputException(f + ": no such results file");
            }
            ResultsCsv.Contents c = ResultsCsv.parse(f, Column.Role.RESULT);
            if (!c.hasHeader()) {
                throw new InputException(f + ": " + (c.tornTail().isEmpty() ? "empty" : "only part of a header") + ", not a results file");
            }
            if (!c.tornTail().isEmpty()) {
                throw new InputException(f + ": the last line is cut short (a run killed while writing it?); complete the shard with "
                        + "experiment --resume before merging");
            }
            if (!c.unknown().isEmpty()) {
                throw new InputException(f + ": written by a newer version (columns " + String.join(", ", c.unknown())
                        + "); merge it with that version");
            }
            Batch b = Batch.read(f.resolveSibling(Batch.FILE));
            if (b == null) {
                unrecorded = f;
            } else if (first == null) {
                first = b;
                firstFile = f;
            } else {
                String diff = first.difference(b, true);
                if (diff != null) {
                    throw new InputException(f + " is of another batch than " + firstFile + " (" + diff + ")");
                }
            }
            if (b != null) {
                int[] s = b.shard();
                if (s[1] != first.shard()[1]) {
                    throw new InputException(f + " is shard " + s[0] + "/" + s[1] + ", " + firstFile + " shard "
                            + first.shard()[0] + "/" + first.shard()[1]);
                }
                shards.add(s[0]);
            }
            if (first != null && unrecorded != null) {
                throw new InputException(unrecorded + " has no batch record (" + Batch.FILE + ") while " + firstFile
                        + " has one: they cannot be checked to belong together");
            }
            for (ResultsCsv.Row r : c.rows()) {
                ResultsCsv.Row prev = byKey.putIfAbsent(r.key(), r);
                if (prev == null) {
                    order.add(r);
                } else if (!prev.sameResults(r)) {
                    throw new InputException(f + ": run " + r.key() + " appears in two shards with different results");
                }
            }
            Path t = f.resolveSibling(ExperimentRunner.TIMINGS_FILE);
            if (Files.isRegularFile(t)) {
                timings.addAll(ResultsCsv.parse(t, Column.Role.TIMING).rows());
            }
        }
        List<Integer> missing = new ArrayList<>();
        int count = first == null ? 0 : first.shard()[1];
        for (int i = 1; i <= count; i++) {
            if (!shards.contains(i)) {
                missing.add(i);
            }
        }
        if (!missing.isEmpty() && !partial) {
            throw new InputException("merge has " + shards.size() + " of " + count + " shards: missing " + list(missing)
                    + " (add --partial to merge them anyway)");
        }
        int rows = ExperimentRunner.writeSorted(outDir, order, timings);
        if (first != null) {
            first.shard(1, 1).write(outDir.resolve(Batch.FILE)); // a partial merge resumes into the whole batch
        }
        return new Merged(target, rows, List.copyOf(missing), count, first != null);
    }

    private static String list(List<Integer> shards) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < shards.size(); i++) {
            if (i == 10 && shards.size() > 12) {
                return sb.append(", ... (").append(shards.size()).append(" in all)").toString();
            }
            if (i > 0) {
                sb.append(", ");
            }
            sb.append(shards.get(i));
        }
        return sb.toString();
    }
}
