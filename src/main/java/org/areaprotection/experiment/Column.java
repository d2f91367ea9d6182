package org.areaprotection.experiment;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.BiFunction;
import java.util.regex.Pattern;
import org.areaprotection.sim.RunResult;

/**
 * The columns of the results files, each defined once: its name in the header, what it holds, the layout
 * version that introduced it and how a finished run fills it. Adding a column is one constant here
 * (with {@code since} = {@link #LAYOUT} + 1 and {@link #LAYOUT} raised): files written before it still
 * read, resume and merge, their rows holding no value for it.
 *
 * <p>Two tables share the key columns: {@code runs.csv} holds what a run gives (equal for every rerun
 * of the same job, so it can be committed and compared byte for byte), {@code timings.csv} beside it the
 * wall times, which differ between reruns. Files of layout 1 held the timing columns inside
 * {@code runs.csv}, between {@code captured_steps} and {@code arrival_steps}; they are still read.
 */
public enum Column {
    MAP("map", Role.KEY, Type.TEXT, 1, (j, r) -> j.map()),
    PLACEMENT("placement", Role.KEY, Type.TEXT, 1, (j, r) -> j.placement()),
    RATIO("ratio", Role.KEY, Type.RATIO, 1, (j, r) -> j.ratio()),
    ATTACKERS("attackers", Role.KEY, Type.COUNT, 1, (j, r) -> Integer.toString(j.attackers())),
    DEFENDERS("defenders", Role.KEY, Type.COUNT, 1, (j, r) -> Integer.toString(j.defenders())),
    /** The job's label: the strategy's name, or with a tuning setting, e.g. {@code bottleneck[radius=8]}. */
    STRATEGY("strategy", Role.KEY, Type.TEXT, 1, (j, r) -> j.label()),
    SEED("seed", Role.KEY, Type.INTEGER, 1, (j, r) -> Long.toString(j.seed())),
    STEPS("steps", Role.KEY, Type.COUNT, 1, (j, r) -> Integer.toString(j.steps())),
    /** Attackers on their targets after step T: the score, lower is better. */
    ARRIVED("arrived", Role.RESULT, Type.COUNT, 1, (j, r) -> Integer.toString(r.arrived())),
    /** Objective 3: the sum of static-map distances from the attackers' final cells to their targets. */
    DISTANCE_SUM("distance_sum", Role.RESULT, Type.COUNT, 1, (j, r) -> Long.toString(r.finalDistanceSum())),
    /** Objective 4: the steps attackers spent on captured targets. */
    CAPTURED_STEPS("captured_steps", Role.RESULT, Type.COUNT, 1, (j, r) -> Long.toString(r.capturedSteps())),
    /** The steps at which attackers arrived, ascending, separated by spaces (the curves over time). */
    ARRIVAL_STEPS("arrival_steps", Role.RESULT, Type.STEPS, 1, (j, r) -> arrivals(r)),
    /** Wall time of the allocation in milliseconds (timings.csv). */
    ALLOCATION_MS("allocation_ms", Role.TIMING, Type.MILLIS, 1, (j, r) -> millis(r.allocationNanos())),
    /** Wall time of the simulation in milliseconds (timings.csv). */
    SIMULATION_MS("simulation_ms", Role.TIMING, Type.MILLIS, 1, (j, r) -> millis(r.simulationNanos())),
    /**
     * The attackers' strategy of a two-sided run ({@code fixed}, {@code reassign}, ...): a key column, last
     * in both tables, written only by two-sided batches, so one-sided files keep layout 2 byte for byte.
     */
    ATTACKER_STRATEGY("attacker_strategy", Role.KEY, Type.TEXT, 3, (j, r) -> j.attackerStrategy());

    /**
     * The newest layout this code writes: 2 moved the timing columns out of runs.csv, 3 adds the trailing
     * {@code attacker_strategy} column to two-sided batches (one-sided ones stay of layout 2).
     */
    public static final int LAYOUT = 3;

    /** The layout of a batch: 3 when its runs are two-sided, else 2. */
    static int layout(boolean twoSided) {
        return twoSided ? LAYOUT : 2;
    }

    /** Whether the column appears only in files of the batches that use it (two-sided ones). */
    boolean optional() {
        return this == ATTACKER_STRATEGY;
    }

    /** What a column is for: identifying the run, its result, or its wall time. */
    public enum Role { KEY, RESULT, TIMING }

    /** The kinds of values, each with the check a row's field must pass. */
    enum Type {
        TEXT("non-empty text", "[^,\"\r\n]+"),
        RATIO("D:A with positive whole numbers", "[1-9]\\d{0,9}:[1-9]\\d{0,9}"),
        COUNT("a whole number >= 0", "\\d{1,18}"),
        INTEGER("a whole number", "-?\\d{1,19}"),
        STEPS("step numbers separated by spaces", "(\\d{1,10}( \\d{1,10})*)?"),
        MILLIS("a time in milliseconds", "\\d{1,15}(\\.\\d{1,9})?");

        final String what;
        final Pattern pattern;

        Type(String what, String regex) {
            this.what = what;
            this.pattern = Pattern.compile(regex);
        }
    }

    private final String header;
    private final Role role;
    private final Type type;
    private final int since;
    private final BiFunction<Job, RunResult, String> value;

    Column(String header, Role role, Type type, int since, BiFunction<Job, RunResult, String> value) {
        this.header = header;
        this.role = role;
        this.type = type;
        this.since = since;
        this.value = value;
    }

    /** The column's name in a header line. */
    public String header() {
        return header;
    }

    public Role role() {
        return role;
    }

    /** The layout version that introduced the column; files of older layouts lack it. */
    public int since() {
        return since;
    }

    /** The field of a finished job's row (no comma, quote or line break). */
    String valueOf(Job job, RunResult result) {
        return value.apply(job, result);
    }

    /** Null when {@code text} is a valid field of this column, else what it should be. */
    String problem(String text) {
        return type.pattern.matcher(text).matches() ? null : type.what;
    }

    /** The column named {@code name} in a header, or null. */
    static Column named(String name) {
        for (Column c : values()) {
            if (c.header.equals(name)) {
                return c;
            }
        }
        return null;
    }

    /** The key columns, then the columns of {@code role}, in declaration order: a table's layout. */
    static List<Column> table(Role role) {
        List<Column> out = new ArrayList<>();
        for (Column c : values()) {
            if (c.role == Role.KEY || c.role == role) {
                out.add(c);
            }
        }
        return List.copyOf(out);
    }

    /** The key columns, in order. */
    static List<Column> key() {
        return Arrays.stream(values()).filter(c -> c.role == Role.KEY).toList();
    }

    private static String arrivals(RunResult r) {
        int[] steps = r.arrivalStep().clone();
        Arrays.sort(steps);
        StringBuilder sb = new StringBuilder();
        for (int s : steps) {
            if (s > 0) {
                if (sb.length() > 0) {
                    sb.append(' ');
                }
                sb.append(s);
            }
        }
        return sb.toString();
    }

    private static String millis(long nanos) {
        return String.format(Locale.ROOT, "%.3f", nanos / 1e6);
    }
}
