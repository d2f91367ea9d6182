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
import org.areaprotection.sim.PlanFile;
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
 * through a temporary file and a rename, so the finished file is the same whatever the number of
 * threads or shards, except for the two timing columns.
 * A shard {@code i/n} takes the jobs whose index in the full list is {@code i-1} modulo n.
 */
public final class ExperimentRunner {
    /** The file name of the results table inside the output folder. */
    public static final String RUNS_FILE = "runs.csv";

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
     * Runs the jobs of the shard that {@code outDir/runs.csv} does not hold yet.
     *
     * @throws InputException when the file exists and {@code resume} is off, or is not a results file
     */
    public static Summary run(List<Job> allJobs, Path outDir, Options options, Progress progress) throws InterruptedException {
        Objects.requireNonNull(allJobs, "jobs");
        Objects.requireNonNull(outDir, "outDir");
        List<Job> jobs = shard(allJobs, options.shardIndex(), options.shardCount());
        checkUniqueKeys(jobs);
        Path file = outDir.resolve(RUNS_FILE);
        try {
            Files.createDirectories(outDir);
            if (Files.exists(file) && !options.resume()) {
                throw new InputException(file + " exists: add --resume to complete it, or choose another --out");
            }
            if (Files.exists(file)) {
                try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
                    ch.truncate(ResultsCsv.completeLength(file)); // drop a torn last line
                }
            }
            Set<String> done = new HashSet<>();
            for (ResultsCsv.Row row : ResultsCsv.read(file)) {
                done.add(row.key());
            }
            if (!Files.exists(file) || Files.size(file) == 0) {
                Files.writeString(file, ResultsCsv.HEADER + "\n", StandardCharsets.UTF_8);
            }
            List<Job> todo = new ArrayList<>();
            for (Job j : jobs) {
                if (!done.contains(j.key())) {
                    todo.add(j);
                }
            }
            runAll(todo, file, options.threads(), options.semantics(), progress);
            rewriteSorted(file);
            return new Summary(file, jobs.size(), todo.size(), jobs.size() - todo.size());
        } catch (IOException e) {
            throw new InputException(file + ": " + e.getMessage());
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
                .params(job.params())
                .semantics(semantics)
                .run();
    }

    private static void runAll(List<Job> todo, Path file, int threads, Semantics semantics, Progress progress)
            throws IOException, InterruptedException {
        if (todo.isEmpty()) {
            return;
        }
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, todo.size()), r -> {
            Thread t = new Thread(r, "experiment-worker");
            t.setDaemon(true);
            return t;
        });
        try (FileChannel out = FileChannel.open(file, StandardOpenOption.WRITE, StandardOpenOption.APPEND)) {
            ExecutorCompletionService<String> done = new ExecutorCompletionService<>(pool);
            for (Job j : todo) {
                done.submit(() -> ResultsCsv.format(j, play(j, semantics)));
            }
            for (int i = 0; i < todo.size(); i++) {
                Future<String> f = done.take();
                String row;
                try {
                    row = f.get();
                } catch (ExecutionException e) {
                    Throwable cause = e.getCause();
                    if (cause instanceof RuntimeException re) {
                        throw re;
                    }
                    throw new IllegalStateException(cause);
                }
                ByteBuffer bytes = ByteBuffer.wrap((row + "\n").getBytes(StandardCharsets.UTF_8));
                while (bytes.hasRemaining()) {
                    out.write(bytes);
                }
                out.force(false);
                if (progress != null) {
                    progress.advance();
                }
            }
        } finally {
            pool.shutdownNow();
            if (progress != null) {
                progress.finish();
            }
        }
    }

    /** Rewrites the file in the canonical row order, dropping repeated keys. */
    private static void rewriteSorted(Path file) {
        writeSorted(file, ResultsCsv.read(file));
    }

    /** Writes the first row of each key atomically, in {@link ResultsCsv#ORDER}. */
    private static int writeSorted(Path file, List<ResultsCsv.Row> rows) {
        Map<String, ResultsCsv.Row> byKey = new HashMap<>();
        for (ResultsCsv.Row r : rows) {
            byKey.putIfAbsent(r.key(), r);
        }
        List<ResultsCsv.Row> unique = new ArrayList<>(byKey.values());
        unique.sort(ResultsCsv.ORDER);
        StringBuilder sb = new StringBuilder(ResultsCsv.HEADER).append('\n');
        for (ResultsCsv.Row r : unique) {
            sb.append(r.text()).append('\n');
        }
        AtomicFile.writeText(file, sb.toString());
        return unique.size();
    }

    /**
     * Joins the {@code runs.csv} of several folders (shards) into {@code outDir/runs.csv}, in the
     * canonical order, so merged shards equal the unsharded result. A run present twice must agree
     * (timings aside).
     *
     * @return the number of rows written
     */
    public static int merge(List<Path> dirs, Path outDir) {
        Map<String, ResultsCsv.Row> byKey = new HashMap<>();
        List<ResultsCsv.Row> order = new ArrayList<>();
        for (Path d : dirs) {
            Path f = Files.isDirectory(d) ? d.resolve(RUNS_FILE) : d;
            if (!Files.exists(f)) {
                throw new InputException(f + ": no such results file");
            }
            for (ResultsCsv.Row r : ResultsCsv.read(f)) {
                ResultsCsv.Row prev = byKey.putIfAbsent(r.key(), r);
                if (prev == null) {
                    order.add(r);
                } else if (!prev.withoutTimings().equals(r.withoutTimings())) {
                    throw new InputException(f + ": run " + r.key() + " appears in two shards with different results");
                }
            }
        }
        return writeSorted(outDir.resolve(RUNS_FILE), order);
    }
}
