package org.areaprotection.experiment;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.areaprotection.AtomicFile;
import org.areaprotection.Digest;
import org.areaprotection.InputException;
import org.areaprotection.Version;

/**
 * What defines a batch of runs, recorded as {@code batch.txt} beside its {@code runs.csv}: the program's
 * version, the results layout, what the caller says the jobs come from (the scenario's name and content
 * digest), the strategies, the parameters, the number of jobs and a digest of every job's key and
 * parameters (the whole list, before sharding), and the shard {@code i/n}. {@code --resume} continues only
 * the same batch and shard; {@code merge} joins only shards of one batch and sees which are missing.
 *
 * <p>The file is text, one {@code key=value} per line after a comment line; lines are compared as
 * written, so any difference (another parameter, another scenario text, another version) counts.
 */
final class Batch {
    static final String FILE = "batch.txt";
    private static final String COMMENT = "# what defines the runs of runs.csv beside this file; --resume and merge check it";
    private static final String SHARD = "shard";
    private final Map<String, String> facts;

    private Batch(Map<String, String> facts) {
        this.facts = facts;
    }

    /**
     * The record of a batch.
     *
     * @param allJobs every job of the batch, all shards, in order
     * @param origin  what the jobs come from, e.g. {@code scenario -> paper.scenario sha256:...}; keys of
     *                letters, digits, {@code . _ -}; values on one line
     * @param eachJob whether the record pins the list of jobs (their keys and parameters); off for batches
     *                that grow, such as a tuning whose grid may change, where each job's label names its
     *                setting so rows of different settings never share a key
     */
    static Batch of(List<Job> allJobs, Map<String, String> origin, int shardIndex, int shardCount, boolean eachJob) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("version", version());
        f.put("layout", Integer.toString(Column.layout(allJobs.stream().anyMatch(Job::twoSided))));
        for (Map.Entry<String, String> e : origin.entrySet()) {
            if (!e.getKey().matches("[A-Za-z0-9._-]+") || e.getKey().equals(SHARD) || e.getValue().contains("\n")) {
                throw new IllegalArgumentException("bad batch fact " + e.getKey() + "=" + e.getValue());
            }
            f.put(e.getKey(), e.getValue());
        }
        Set<String> strategies = new LinkedHashSet<>();
        Set<String> params = new LinkedHashSet<>();
        Digest sha = new Digest();
        for (Job j : allJobs) {
            strategies.add(j.strategy());
            params.add(j.params().toString());
            sha.add(j.key() + "\t" + j.params() + "\n");
        }
        f.put("strategies", String.join(",", strategies));
        Set<String> attackers = new LinkedHashSet<>();
        for (Job j : allJobs) {
            if (j.twoSided()) {
                attackers.add(j.attackerStrategy());
            }
        }
        if (!attackers.isEmpty()) {
            f.put("attacker-strategies", String.join(",", attackers)); // one-sided records stay as they were
        }
        if (eachJob) {
            f.put("params", params.size() == 1 ? params.iterator().next() : params.size() + " settings");
            f.put("jobs", allJobs.size() + " " + sha.text());
        } else {
            f.put("jobs", "any, each labelled by its setting");
        }
        f.put(SHARD, shardIndex + "/" + shardCount);
        return new Batch(f);
    }

    /** The same batch as another shard. */
    Batch shard(int index, int count) {
        Map<String, String> f = new LinkedHashMap<>(facts);
        f.put(SHARD, index + "/" + count);
        return new Batch(f);
    }

    /** {@code i/n} of the shard, as {@code int[] {i, n}}. */
    int[] shard() {
        String[] p = facts.getOrDefault(SHARD, "").split("/", -1);
        try {
            int i = Integer.parseInt(p[0]);
            int n = Integer.parseInt(p[1]);
            if (n >= 1 && i >= 1 && i <= n) {
                return new int[] {i, n};
            }
        } catch (RuntimeException e) {
            // fall through
        }
        return null;
    }

    /** The first fact (other than the shard when {@code ignoreShard}) in which two records differ, or null. */
    String difference(Batch other, boolean ignoreShard) {
        Set<String> keys = new LinkedHashSet<>(facts.keySet());
        keys.addAll(other.facts.keySet());
        for (String k : keys) {
            if (ignoreShard && k.equals(SHARD)) {
                continue;
            }
            String a = facts.get(k);
            String b = other.facts.get(k);
            if (!Objects.equals(a, b)) {
                return k + " " + (a == null ? "(none)" : shorten(a)) + " vs " + (b == null ? "(none)" : shorten(b));
            }
        }
        return null;
    }

    private static String shorten(String s) {
        return s.length() > 60 ? s.substring(0, 57) + "..." : s;
    }

    void write(Path file) {
        StringBuilder sb = new StringBuilder(COMMENT).append('\n');
        for (Map.Entry<String, String> e : facts.entrySet()) {
            sb.append(e.getKey()).append('=').append(e.getValue()).append('\n');
        }
        AtomicFile.writeText(file, sb.toString());
    }

    /**
     * Reads a record, or null when there is none.
     *
     * @throws InputException when the file is not a batch record
     */
    static Batch read(Path file) {
        if (!Files.exists(file)) {
            return null;
        }
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException | RuntimeException e) {
            throw new InputException(file + ": cannot read the batch record (" + e.getMessage() + ")");
        }
        Map<String, String> f = new LinkedHashMap<>();
        List<String> bad = new ArrayList<>();
        for (String l : lines) {
            if (l.startsWith("#") || l.isBlank()) {
                continue;
            }
            int eq = l.indexOf('=');
            if (eq <= 0) {
                bad.add(l);
            } else {
                f.put(l.substring(0, eq), l.substring(eq + 1));
            }
        }
        Batch b = new Batch(f);
        if (!bad.isEmpty() || !f.containsKey("version") || b.shard() == null) {
            throw new InputException(file + ": not a batch record (expected key=value lines with version and shard)");
        }
        return b;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Batch b && b.facts.equals(facts);
    }

    @Override
    public int hashCode() {
        return facts.hashCode();
    }

    /** The project's version ({@link Version#get()}); {@code unknown} outside a build. */
    static String version() {
        return Version.get();
    }
}
