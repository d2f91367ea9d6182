package org.areaprotection.experiment;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorCompletionService;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Semantics;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

/**
 * Runs a list of jobs on a thread pool and appends one CSV row per finished run to
 * {@code OUT/runs.csv} at once, so an interrupted batch loses at most the runs in flight.
 *
 * <p>Guarantees: each row is written with a single write and forced to disk; {@code resume} drops a torn
 * last line and runs only the jobs whose key is missing, so no row is lost or doubled; when the batch
 * (or shard) completes, the file is rewritten in the canonical row order ({@link ResultsCsv#ORDER})
 * through a temporary file and a rename, so the finished file is the same byte for byte whatever the
 * number of threads or shards; the wall times, which differ between reruns, go to {@code timings.csv}.
 * A shard {@code i/n} takes the jobs whose index in the full list is {@code i-1} modulo n.
 */
public final class ExperimentRunner {
    /** The file name of the results table inside the output folder. */
    public static final String RUNS_FILE = "runs.csv";
    /** The file name of the wall times beside it (not committed: they differ between reruns). */
    public static final String TIMINGS_FILE = "timings.csv";
    /** The file name of the batch record beside it. */
    public static final String BATCH_FILE = Batch.FILE;

    /**
     * How to run a batch. Shards are 1-based: {@code shardIndex} in 1..shardCount. Every run of the
     * batch plays under {@code semantics}.
     */
    public record Options(int threads, boolean resume, int shardIndex, int shardCount, Semantics semantics) {
        public Options(int threads, boolean resume, int shardIndex, int shardCount) {
            this(threads, resume, shardIndex, shardCount, Semantics.STANDARD);
        }

        public Options {
            Objects.requireNonNull(semantics, "semantics");
            if (threads < 1) {
                throw new IllegalArgumentException("threads must be at least 1, got " + threads);
            }
            if (shardCount < 1 || shardIndex < 1 || shardIndex > shardCount) {
                throw new IllegalArgumentException("shard " + shardIndex + "/" + shardCount + " is not i/n with 1 <= i <= n");
            }
        }

        public static Options defaults() {
            return new Options(Runtime.getRuntime().availableProcessors(), false, 1, 1);
        }
    }

    /** What a batch did: jobs in its shard, how many ran now, how many were already there. */
    public record Summary(Path file, int jobs, int ran, int skipped) {
    }

    private ExperimentRunner() {
    }

    /** The jobs of one shard, in order. */
    public static List<Job> shard(List<Job> jobs, int index, int count) {
        List<Job> mine = new ArrayList<>();
        for (int i = 0; i < jobs.size(); i++) {
            if (i % count == index - 1) {
                mine.add(jobs.get(i));
            }
        }
        return mine;
    }

    /**
     * Runs the jobs of the shard that {@code outDir/runs.csv} does not hold yet, with no facts about where
     * the jobs come from beyond the jobs themselves.
     *
     * @see #run(List, Path, Options, Progress, Map)
     */
    public static Summary run(List<Job> allJobs, Path outDir, Options options, Progress progress) throws InterruptedException {
        return run(allJobs, outDir, options, progress, Map.of());
    }

    /**
     * Runs the jobs of the shard that {@code outDir/runs.csv} does not hold yet. Writes the batch record
     * ({@code batch.txt}: version, {@code origin}, the jobs' digest, the shard), then appends each finished
     * run to {@code runs.csv} and its wall times to {@code timings.csv}.
     *
     * <p>With {@code resume}, everything is checked before anything is changed: the file must be a
     * results file and its record that of the same batch and shard (a file of layout 1, written before
     * records existed, is taken as it is and rewritten in the current layout); a refused resume leaves
     * every file byte for byte as it was.
     *
     * @param origin what the jobs come from, recorded and compared, e.g. the scenario's digest
     * @throws InputException when the file exists and {@code resume} is off, is not a results file, or holds
     *                        another batch
     */
    public static Summary run(List<Job> allJobs, Path outDir, Options options, Progress progress, Map<String, String> origin)
            throws InterruptedException {
        return run(allJobs, outDir, options, progress, origin, true);
    }

    /**
     * As {@link #run(List, Path, Options, Progress, Map)}, for a batch that may grow: the record pins the
     * origin and the strategies but not the list of jobs, so a resume may add jobs (a tuning with another
     * grid). Only for jobs whose labels name everything their parameters add to the origin's.
     */
    static Summary runGrowing(List<Job> allJobs, Path outDir, Options options, Progress progress, Map<String, String> origin)
            throws InterruptedException {
        return run(allJobs, outDir, options, progress, origin, false);
    }

    private static Summary run(List<Job> allJobs, Path outDir, Options options, Progress progress, Map<String, String> origin,
            boolean eachJob) throws InterruptedException {
        return runParts(List.of(prepare(allJobs, outDir, options, origin, eachJob)), options, progress).get(0);
    }

    /** One batch of {@link #runAll}: its jobs, its output folder and what they come from. */
    public record Part(List<Job> jobs, Path outDir, Map<String, String> origin) {
        public Part {
            Objects.requireNonNull(jobs, "jobs");
            Objects.requireNonNull(outDir, "outDir");
            Objects.requireNonNull(origin, "origin");
        }
    }

    /**
     * Runs several batches on one thread pool, each into its own folder exactly as
     * {@link #run(List, Path, Options, Progress, Map)} would (same checks, same files, byte for byte), but
     * without waiting for one batch's last runs before the next batch's first: the pool takes the runs of
     * all batches in order, so that no worker idles at the end of a batch while another finishes its last
     * run. Every batch is checked before any runs.
     *
     * @return one summary per part, in order
     */
    public static List<Summary> runAll(List<Part> parts, Options options, Progress progress) throws InterruptedException {
        Objects.requireNonNull(parts, "parts");
        List<Prepared> prepared = new ArrayList<>();
        for (Part part : parts) {
            prepared.add(prepare(part.jobs(), part.outDir(), options, part.origin(), true));
        }
        return runParts(prepared, options, progress);
    }

    /** A batch checked and started (record and headers written): the jobs it still has to run. */
    private record Prepared(Path dir, Path file, Path timings, int jobs, List<Job> todo) {
    }

    /** The checks and the first writes of a batch: everything before its runs. */
    private static Prepared prepare(List<Job> allJobs, Path outDir, Options options, Map<String, String> origin, boolean eachJob) {
        Objects.requireNonNull(allJobs, "jobs");
        Objects.requireNonNull(outDir, "outDir");
        List<Job> jobs = shard(allJobs, options.shardIndex(), options.shardCount());
        checkUniqueKeys(jobs);
        if (options.semantics() != Semantics.STANDARD) {
            for (Job j : allJobs) {
                if (j.twoSided() && !j.attackerStrategy().equals(AttackerStrategies.defaultName())) {
                    throw new InputException("--semantics " + options.semantics().key() + " plays the paper's fixed attackers only; "
                            + "attacker strategy " + j.attackerStrategy() + " is refused");
                }
            }
            // recorded, so that a standard batch is never resumed or merged with prototype runs (standard records unchanged)
            Map<String, String> withSemantics = new java.util.TreeMap<>(origin);
            withSemantics.put("semantics", options.semantics().key());
            origin = withSemantics;
        }
        Batch batch = Batch.of(allJobs, origin, options.shardIndex(), options.shardCount(), eachJob);
        Path file = outDir.resolve(RUNS_FILE);
        Path timings = outDir.resolve(TIMINGS_FILE);
        Path record = outDir.resolve(Batch.FILE);
        try {
            Set<String> done = new HashSet<>();
            boolean fresh = !Files.exists(file);
            if (!fresh) {
                if (!options.resume()) {
                    throw new InputException(file + " exists: add --resume to complete it, or choose another --out");
                }
                ResultsCsv.Contents runs = checkResumable(file, record, batch);
                ResultsCsv.Contents times = Files.exists(timings) ? ResultsCsv.parse(timings, Column.Role.TIMING) : null;
                // checked: from here on the files change
                if (runs.layout1()) {
                    writeSorted(outDir, runs.rows(), List.of());
                } else {
                    truncate(file, runs.complete()); // drop a torn last line
                    if (times != null) {
                        truncate(timings, times.complete());
                    }
                }
                for (ResultsCsv.Row row : runs.rows()) {
                    done.add(row.key());
                }
            }
            Files.createDirectories(outDir);
            batch.write(record);
            boolean twoSided = allJobs.stream().anyMatch(Job::twoSided);
            if (fresh || Files.size(file) == 0) {
                Files.writeString(file, ResultsCsv.header(Column.Role.RESULT, twoSided) + "\n", StandardCharsets.UTF_8);
            }
            if (fresh || !Files.exists(timings) || Files.size(timings) == 0) {
                Files.writeString(timings, ResultsCsv.header(Column.Role.TIMING, twoSided) + "\n", StandardCharsets.UTF_8);
            }
            List<Job> todo = new ArrayList<>();
            for (Job j : jobs) {
                if (!done.contains(j.key())) {
                    todo.add(j);
                }
            }
            return new Prepared(outDir, file, timings, jobs.size(), todo);
        } catch (IOException e) {
            throw new InputException(file + ": " + e.getMessage());
        }
    }

    /** Plays the prepared batches' runs on one pool, then rewrites each batch's files in canonical order. */
    private static List<Summary> runParts(List<Prepared> parts, Options options, Progress progress) throws InterruptedException {
        Path current = parts.isEmpty() ? null : parts.get(0).file();
        try {
            playAll(parts, options.threads(), options.semantics(), progress);
            List<Summary> out = new ArrayList<>();
            for (Prepared p : parts) {
                current = p.file();
                rewriteSorted(p.dir());
                out.add(new Summary(p.file(), p.jobs(), p.todo().size(), p.jobs() - p.todo().size()));
            }
            return out;
        } catch (IOException e) {
            throw new InputException(current + ": " + e.getMessage());
        }
    }

    /** The contents of a file to resume, after checking it is a results file of this batch; changes nothing. */
    private static ResultsCsv.Contents checkResumable(Path file, Path record, Batch batch) {
        ResultsCsv.Contents runs = ResultsCsv.parse(file, Column.Role.RESULT);
        if (!runs.unknown().isEmpty()) {
            throw new InputException(file + ": written by a newer version (columns " + String.join(", ", runs.unknown())
                    + "); resume it with that version");
        }
        Batch recorded = Batch.read(record);
        if (recorded == null) {
            if (runs.hasHeader() && !runs.layout1()) {
                throw new InputException(file + ": no batch record " + record.getFileName()
                        + " beside it, so it cannot be checked to hold this batch; choose another --out");
            }
            return runs; // layout 1 (before records) or not even a header: nothing to compare
        }
        String diff = recorded.difference(batch, false);
        if (diff != null) {
            throw new InputException(file + " holds another batch (" + diff + "); resume with the same scenario, strategies, "
                    + "parameters and shard, or choose another --out");
        }
        return runs;
    }

    private static void truncate(Path file, long length) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
            ch.truncate(length);
        }
    }

    private static void checkUniqueKeys(List<Job> jobs) {
        Set<String> keys = new HashSet<>();
        for (Job j : jobs) {
            if (!keys.add(j.key())) {
                throw new IllegalArgumentException("two jobs share the key " + j.key());
            }
        }
    }

    /** Plays one job: builds its instance and strategy, runs it; the row is the caller's to write. */
    public static RunResult play(Job job) {
        return play(job, Semantics.STANDARD);
    }

    /** As {@link #play(Job)} under the given semantics. */
    public static RunResult play(Job job, Semantics semantics) {
        return new Simulation(job.instance().apply(job.seed()), Strategies.create(job.strategy(), job.params()), job.seed())
                .attackers(AttackerStrategies.create(job.twoSided() ? job.attackerStrategy() : AttackerStrategies.defaultName(), job.params()))
                .params(job.params())
                .semantics(semantics)
                .run();
    }

    private static void playAll(List<Prepared> parts, int threads, Semantics semantics, Progress progress)
            throws IOException, InterruptedException {
        // every run with the index of its batch, in the batches' order. Longest first (by a guess per
        // strategy) was tried: in paired runs it cost about 5% more process CPU on `paper` (likely the long
        // multi-stage runs, then side by side, competing for the caches) for no wall time; each of the
        // matrix's cells mixes long and short runs anyway. When a run starts changes nothing in its row; rows are rewritten in
        // canonical order at the end.
        int total = 0;
        for (Prepared p : parts) {
            total += p.todo().size();
        }
        if (total == 0) {
            return;
        }
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, total), r -> {
            Thread t = new Thread(r, "experiment-worker");
            t.setDaemon(true);
            return t;
        });
        List<FileChannel> outs = new ArrayList<>();
        List<FileChannel> times = new ArrayList<>();
        try {
            for (Prepared p : parts) {
                outs.add(FileChannel.open(p.file(), StandardOpenOption.WRITE, StandardOpenOption.APPEND));
                times.add(FileChannel.open(p.timings(), StandardOpenOption.WRITE, StandardOpenOption.APPEND));
            }
            ExecutorCompletionService<Finished> done = new ExecutorCompletionService<>(pool);
            for (int b = 0; b < parts.size(); b++) {
                int batch = b;
                for (Job j : parts.get(b).todo()) {
                    done.submit(() -> new Finished(batch, ResultsCsv.Row.of(j, play(j, semantics))));
                }
            }
            for (int i = 0; i < total; i++) {
                Future<Finished> f = done.take();
                Finished row;
                try {
                    row = f.get();
                } catch (ExecutionException e) {
                    Throwable cause = e.getCause();
                    if (cause instanceof RuntimeException re) {
                        throw re;
                    }
                    throw new IllegalStateException(cause);
                }
                FileChannel out = outs.get(row.batch());
                append(out, row.row().text());
                out.force(false);
                append(times.get(row.batch()), row.row().timingsText()); // wall times are not worth a sync of their own
                if (progress != null) {
                    progress.advance();
                }
            }
        } finally {
            pool.shutdownNow();
            for (FileChannel ch : outs) {
                ch.close();
            }
            for (FileChannel ch : times) {
                ch.close();
            }
            if (progress != null) {
                progress.finish();
            }
        }
    }

    /** A finished run's row and the batch it belongs to. */
    private record Finished(int batch, ResultsCsv.Row row) {
    }

    /** One line in a single write, so a kill leaves at most a torn last line. */
    private static void append(FileChannel ch, String line) throws IOException {
        ByteBuffer bytes = ByteBuffer.wrap((line + "\n").getBytes(StandardCharsets.UTF_8));
        while (bytes.hasRemaining()) {
            ch.write(bytes);
        }
    }

    /** Rewrites runs.csv and timings.csv of a folder in the canonical row order, dropping repeated keys. */
    private static void rewriteSorted(Path dir) {
        Path timings = dir.resolve(TIMINGS_FILE);
        List<ResultsCsv.Row> times = Files.exists(timings) ? ResultsCsv.parse(timings, Column.Role.TIMING).rows() : List.of();
        writeSorted(dir, ResultsCsv.read(dir.resolve(RUNS_FILE)), times);
    }

    /**
     * Writes the first row of each key atomically, in {@link ResultsCsv#ORDER}, into runs.csv and its wall
     * times (from the row itself, else from {@code timings}) into timings.csv; timings.csv first, so that
     * runs.csv, the file that counts, is replaced last.
     */
    static int writeSorted(Path dir, List<ResultsCsv.Row> rows, List<ResultsCsv.Row> timings) {
        Map<String, ResultsCsv.Row> byKey = new HashMap<>();
        for (ResultsCsv.Row r : rows) {
            byKey.putIfAbsent(r.key(), r);
        }
        Map<String, ResultsCsv.Row> timed = new HashMap<>();
        for (ResultsCsv.Row t : timings) {
            timed.putIfAbsent(t.key(), t);
        }
        List<ResultsCsv.Row> unique = new ArrayList<>();
        for (ResultsCsv.Row r : byKey.values()) {
            ResultsCsv.Row t = timed.get(r.key());
            unique.add(!r.hasTimings() && t != null ? r.withTimings(t) : r);
        }
        unique.sort(ResultsCsv.ORDER);
        AtomicFile.writeText(dir.resolve(TIMINGS_FILE), ResultsCsv.text(Column.Role.TIMING, unique));
        AtomicFile.writeText(dir.resolve(RUNS_FILE), ResultsCsv.text(Column.Role.RESULT, unique));
        return unique.size();
    }
}
