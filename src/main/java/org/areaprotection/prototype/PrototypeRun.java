package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;
import java.util.function.IntConsumer;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Trajectory;
import org.areaprotection.strategy.Allocation;
import org.areaprotection.strategy.DefenderView;
import org.areaprotection.strategy.Observation;
import org.areaprotection.strategy.Strategy;

/**
 * Plays one run as the authors' 2017 prototype (github.com/czmarikaivanova/MALD at 9fd796d) plays it:
 * each round the attackers move one at a time in list order, then (first round only) the strategy
 * allocates from the defenders' starts and the attackers' cells after that move, then the defenders
 * move one at a time; the run ends after the instance's steps or when every attacker has arrived.
 * {@code random}, {@code greedy} and {@code bottleneck} are the prototype's RND, GRD and SIM with its
 * fixed generators (so the seed does not matter for them); any other strategy allocates as it always
 * does (from that same moment) and then plays under the prototype's movement.
 *
 * <p>The result is the project's {@link RunResult}: {@code arrivalStep} per attacker (the round after
 * which it first stood on its target), so per-round counts follow. Frames are recorded per phase; after
 * an early end the last frame repeats. Where the prototype itself would have crashed or exited, the run
 * continues (a defender without a destination stays) and the allocation's explanation says so.
 */
public final class PrototypeRun {
    private PrototypeRun() {
    }

    /**
     * Plays the run.
     *
     * @param params the run's parameters; those the prototype model cannot honour (the standard mover's
     *               {@code move.*}, the bottleneck strategy's own) are refused
     * @throws InputException for a parameter the prototype model cannot honour
     */
    public static RunResult play(Instance instance, Strategy strategy, Params params, long seed, boolean recording) {
        return play(instance, strategy, params, seed, recording, null);
    }

    /**
     * As {@link #play(Instance, Strategy, Params, long, boolean)}, calling {@code afterStep} (if not null)
     * with t after each round t that is played, for progress reports; it sees nothing of the run. A run
     * that ends early (every attacker arrived) makes no calls for the rounds it skips.
     */
    public static RunResult play(Instance instance, Strategy strategy, Params params, long seed, boolean recording,
            IntConsumer afterStep) {
        return play(instance, strategy, params, seed, recording, true, PathFrequency.FIRST_REACHED, new ArrayList<>(), afterStep);
    }

    /** As {@link #play(Instance, Strategy, Params, long, boolean)}; without shortcuts every draw is played. */
    static RunResult play(Instance instance, Strategy strategy, Params params, long seed, boolean recording, boolean shortcuts) {
        return play(instance, strategy, params, seed, recording, shortcuts, PathFrequency.FIRST_REACHED, new ArrayList<>());
    }

    /**
     * The general form: {@code tieBreak} decides SIM's tied most-used cells, and {@code tieSizes}
     * receives the number of candidates at each of them.
     */
    static RunResult play(Instance instance, Strategy strategy, Params params, long seed, boolean recording, boolean shortcuts,
            PathFrequency.TieBreak tieBreak, List<Integer> tieSizes) {
        return play(instance, strategy, params, seed, recording, shortcuts, tieBreak, tieSizes, null);
    }

    private static RunResult play(Instance instance, Strategy strategy, Params params, long seed, boolean recording, boolean shortcuts,
            PathFrequency.TieBreak tieBreak, List<Integer> tieSizes, IntConsumer afterStep) {
        Objects.requireNonNull(instance, "instance");
        Objects.requireNonNull(strategy, "strategy");
        Objects.requireNonNull(params, "params");
        Kind kind = Kind.of(strategy.name());
        requireHonourable(strategy.name(), params);
        StaticGrid grid = new StaticGrid(instance.map());
        Match match = new Match(instance, grid, shortcuts);
        match.tieBreak = tieBreak;
        int m = instance.attackers();
        int n = instance.defenders();
        int steps = instance.steps();
        List<int[]> trajectory = recording ? new ArrayList<>(2 * steps + 1) : null;
        if (trajectory != null) {
            trajectory.add(match.cell.clone());
        }
        SplittableRandom root = new SplittableRandom(seed);
        SplittableRandom strategyRng = root.split();
        int[] arrivalStep = new int[m];
        int arrived = 0;
        Allocation allocation = null;
        long allocationNanos = 0;
        long t0 = System.nanoTime();
        int t = 1;
        for (; t <= steps && arrived < m; t++) {
            match.moveAll(match.attackerOrder);
            for (int a = 0; a < m; a++) {
                if (arrivalStep[a] == 0 && match.atGoal(a)) {
                    arrivalStep[a] = t;
                    arrived++;
                }
            }
            if (trajectory != null) {
                trajectory.add(match.cell.clone());
            }
            if (t == 1) {
                long a0 = System.nanoTime();
                allocation = allocate(kind, strategy, match, strategyRng);
                allocationNanos = System.nanoTime() - a0;
            } else if (kind == Kind.OTHER && strategy.reallocates()) {
                reallocate(strategy, match, t);
            }
            match.moveAll(match.defenderOrder);
            if (trajectory != null) {
                trajectory.add(match.cell.clone());
            }
            if (afterStep != null) {
                afterStep.accept(t);
            }
        }
        if (trajectory != null) {
            for (; t <= steps; t++) {
                trajectory.add(match.cell.clone());
                trajectory.add(match.cell.clone());
            }
        }
        if (allocation == null) {
            allocation = new Allocation(defenderGoals(match), List.of("no round was played"));
        }
        long simulationNanos = System.nanoTime() - t0 - allocationNanos;
        tieSizes.addAll(match.tieSizes);
        int[] last = match.cell;
        long distanceSum = RunResult.finalDistanceSum(arrivalStep, instance.map().cells(), a -> {
            int target = instance.attackerTarget(a);
            return grid.connected(last[a], target) ? grid.field(target)[last[a]] : DistanceFields.UNREACHABLE;
        });
        long captured = RunResult.capturedSteps(arrivalStep, steps);
        return new RunResult(instance, strategy.name(), seed, allocation, arrived, arrivalStep, match.cell.clone(),
                distanceSum, captured, trajectory == null ? null : Trajectory.of(m, m + n, trajectory.toArray(new int[0][])), allocationNanos, simulationNanos, match.search.searches,
                match.search.expansions);
    }

    /**
     * Refuses parameters the prototype model cannot honour: the standard mover's {@code move.*}, and
     * the settings of random, greedy and bottleneck, which become the prototype's fixed RND, GRD, SIM.
     *
     * @throws InputException naming the first such parameter
     */
    public static void requireHonourable(String strategy, Params params) {
        Kind kind = Kind.of(strategy);
        for (String key : new java.util.TreeSet<>(params.asMap().keySet())) {
            if (key.startsWith("move.") || (kind != Kind.OTHER && key.startsWith(strategy + "."))) {
                throw new InputException("parameter " + key + " cannot be honoured under --semantics prototype"
                        + " (the prototype's " + (key.startsWith("move.") ? "movement" : strategy) + " has no such setting)");
            }
        }
    }

    /** The three strategies the prototype has, by the project's registry names. */
    enum Kind {
        RND, GRD, SIM, OTHER;

        static Kind of(String name) {
            return switch (name) {
                case "random" -> RND;
                case "greedy" -> GRD;
                case "bottleneck" -> SIM;
                default -> OTHER;
            };
        }
    }

    private static Allocation allocate(Kind kind, Strategy strategy, Match match, SplittableRandom rng) {
        List<String> lines = new ArrayList<>();
        switch (kind) {
            case RND -> {
                SimpleAllocations.random(match, new JavaRandom(10));
                lines.add("prototype RND: the targets shuffled by Random(10), handed out in the defenders' list order");
            }
            case GRD -> {
                SimpleAllocations.greedy(match);
                lines.add("prototype GRD: defenders shuffled by Random(111) for good, each takes the nearest free target");
            }
            case SIM -> {
                lines.addAll(PathFrequency.allocate(match));
            }
            case OTHER -> {
                Allocation a = strategy.allocate(view(match), rng);
                Objects.requireNonNull(a, () -> strategy.name() + " returned no allocation");
                checkCount(strategy, a.goals().length, match);
                for (int d = 0; d < match.defenders(); d++) {
                    match.setGoal(match.attackers + d, a.goal(d));
                }
                lines.addAll(a.explanation());
                lines.add("allocated after the attackers' first move; played under the prototype's movement");
                for (String f : match.failures) {
                    lines.add("note: " + f);
                }
                return new Allocation(defenderGoals(match), lines, a.groups());
            }
            default -> throw new AssertionError(kind);
        }
        for (String f : match.failures) {
            lines.add("note: " + f);
        }
        return new Allocation(defenderGoals(match), lines);
    }

    private static void reallocate(Strategy strategy, Match match, int t) {
        int m = match.attackers;
        int[] goals = defenderGoals(match);
        int[] next = strategy.reallocate(new Observation(view(match), t, Arrays.copyOfRange(match.cell, 0, m),
                Arrays.copyOfRange(match.cell, m, match.agents), goals.clone()));
        if (next != null) {
            checkCount(strategy, next.length, match);
            for (int d = 0; d < next.length; d++) {
                if (next[d] != goals[d]) {
                    match.setGoal(m + d, next[d]);
                }
            }
        }
    }

    private static void checkCount(Strategy strategy, int goals, Match match) {
        if (goals != match.defenders()) {
            throw new IllegalStateException(strategy.name() + ": " + goals + " goals for " + match.defenders() + " defenders");
        }
    }

    private static DefenderView view(Match match) {
        int m = match.attackers;
        return new DefenderView(match.instance.map(), match.instance.defenderStarts(), Arrays.copyOfRange(match.cell, 0, m),
                match.instance.attackerTargets());
    }

    /** Each defender's destination, its start where it has none. */
    private static int[] defenderGoals(Match match) {
        int m = match.attackers;
        int[] goals = new int[match.defenders()];
        for (int d = 0; d < goals.length; d++) {
            goals[d] = match.goal[m + d] >= 0 ? match.goal[m + d] : match.instance.defenderStart(d);
        }
        return goals;
    }
}
