package org.areaprotection.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;
import java.util.function.IntConsumer;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.attack.AttackerStrategy;
import org.areaprotection.attack.AttackerView;
import org.areaprotection.attack.Orders;
import org.areaprotection.grid.GridMap;
import org.areaprotection.move.Mover;
import org.areaprotection.move.MoverParameters;
import org.areaprotection.move.Team;
import org.areaprotection.strategy.Allocation;
import org.areaprotection.strategy.DefenderView;
import org.areaprotection.strategy.Observation;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.strategy.Strategy;

/**
 * Plays one run (docs/model.md §3): the strategy allocates at t = 0 from a {@link DefenderView}, then T steps of
 * the attackers' phase followed by the defenders' phase, both teams moved by LRA*. Attackers standing on
 * their targets after their phase have arrived and stay.
 *
 * <p>A run is a pure function of (instance, strategy, parameters, seed): the seed's generator is split
 * into one stream for the strategy and one for movement, so a strategy that draws more numbers does not
 * shift the movers' tie-breaks. Every phase is checked with {@link RunValidator} as it is played, and
 * every allocation for injectivity, so an invalid run is a bug that surfaces as
 * {@link IllegalStateException}, never as a result.
 *
 * <pre>{@code
 * RunResult r = new Simulation(instance, Strategies.create("greedy", Params.empty()), 7).recording(true).run();
 * }</pre>
 */
public final class Simulation {
    private final Instance instance;
    private final Strategy strategy;
    private final long seed;
    private Params params = Params.empty();
    private boolean recording;
    private AttackerStrategy attack;
    private Semantics semantics = Semantics.STANDARD;
    private IntConsumer afterStep;

    public Simulation(Instance instance, Strategy strategy, long seed) {
        this.instance = Objects.requireNonNull(instance, "instance");
        this.strategy = Objects.requireNonNull(strategy, "strategy");
        this.seed = seed;
    }

    /**
     * The run's parameters: the mover's ({@link MoverParameters}) and maybe the strategy's (the same
     * parameters may be given to {@link org.areaprotection.strategy.Strategies#create}).
     *
     * @throws org.areaprotection.InputException for a key no component declares or a bad value, before any work
     */
    public Simulation params(Params p) {
        Objects.requireNonNull(p, "params").check(Strategies.runParameters());
        this.params = p;
        return this;
    }

    /**
     * The attackers' strategy ({@link AttackerStrategies}); without one, or with {@code fixed}, every
     * attacker keeps the instance's target and the run is the one-sided run of before, move for move.
     */
    public Simulation attackers(AttackerStrategy strategy) {
        this.attack = Objects.requireNonNull(strategy, "strategy");
        return this;
    }

    /**
     * Calls {@code listener} with t after every step t = 1..T, on the thread that runs; for progress
     * reports. It sees nothing of the run and cannot change it. Null: no calls (the default). Under
     * {@link Semantics#PROTOTYPE} the run ends once every attacker has arrived, so the calls stop there.
     */
    public Simulation afterEachStep(IntConsumer listener) {
        this.afterStep = listener;
        return this;
    }

    /** Whether to keep every frame in the result (for plan files and pictures). */
    public Simulation recording(boolean on) {
        this.recording = on;
        return this;
    }

    /** The model of play (default {@link Semantics#STANDARD}). */
    public Simulation semantics(Semantics s) {
        this.semantics = Objects.requireNonNull(s, "semantics");
        return this;
    }

    public RunResult run() {
        if (semantics == Semantics.PROTOTYPE) {
            if (attack != null && attack.replans()) {
                // the prototype's model has its own fixed attackers; re-planning ones have no place in it
                throw new org.areaprotection.InputException("--semantics prototype plays the paper's fixed attackers only; attacker strategy "
                        + attack.name() + " is refused");
            }
            return org.areaprotection.prototype.PrototypeRun.play(instance, strategy, params, seed, recording, afterStep);
        }
        GridMap map = instance.map();
        int m = instance.attackers();
        int n = instance.defenders();
        int agents = m + n;
        int steps = instance.steps();

        SplittableRandom root = new SplittableRandom(seed);
        SplittableRandom strategyRng = root.split();
        SplittableRandom moveRng = root.split();

        DefenderView view = new DefenderView(map, instance.defenderStarts(), instance.attackerStarts(), instance.attackerTargets());
        long t0 = System.nanoTime();
        Allocation allocation = strategy.allocate(view, strategyRng);
        long allocationNanos = System.nanoTime() - t0;
        Objects.requireNonNull(allocation, () -> strategy.name() + " returned no allocation");
        checkGoals(allocation.goals(), n, map, "allocation");

        long t1 = System.nanoTime();
        long cpu1 = threadCpu();
        int[] goals = new int[agents];
        for (int a = 0; a < m; a++) {
            goals[a] = instance.attackerTarget(a);
        }
        for (int d = 0; d < n; d++) {
            goals[m + d] = allocation.goal(d);
        }
        // the mover's settings, read in this one place
        Mover mover = Mover.lraStar(map, m, instance.starts(), goals, MoverParameters.settings(params), moveRng);
        Trajectory trajectory = recording ? new Trajectory(m, agents, 2 * steps + 1) : null;
        RunValidator validator = new RunValidator(instance);
        List<String> problems = new ArrayList<>();
        int[] prev = instance.starts();
        int[] next = new int[agents];
        if (trajectory != null) {
            trajectory.add(prev);
        }
        int[] arrivalStep = new int[m];
        int arrived = 0;
        int[] currentGoals = allocation.goals();
        int reallocations = 0;
        long reallocationNanos = 0;
        Attack side = new Attack(attack == null ? AttackerStrategies.create(AttackerStrategies.defaultName(), params) : attack,
                map, instance, arrivalStep, root.split());
        validator.targets(side.targets);
        for (int t = 1; t <= steps; t++) {
            side.beforePhase(t, prev, arrivalStep, mover);
            mover.movePhase(Team.ATTACKERS);
            for (int a = 0; a < m; a++) {
                if (arrivalStep[a] == 0 && mover.cellOf(a) == side.targets[a]) {
                    arrivalStep[a] = t;
                    arrived++;
                    mover.freeze(a);
                }
            }
            record(mover, validator, 2 * t - 1, prev, next, trajectory, problems);
            side.afterPhase(prev, next, arrivalStep, mover);
            int[] swap = prev;
            prev = next;
            next = swap;

            int[] newGoals = null;
            if (strategy.reallocates()) {
                long r0 = System.nanoTime();
                newGoals = strategy.reallocate(new Observation(view, t, slice(prev, 0, m), slice(prev, m, agents), currentGoals.clone()));
                reallocationNanos += System.nanoTime() - r0;
            }
            if (newGoals != null) {
                reallocations++;
                checkGoals(newGoals, n, map, "reallocation at step " + t);
                currentGoals = newGoals.clone();
                for (int d = 0; d < n; d++) {
                    mover.setGoal(m + d, currentGoals[d]);
                }
            }
            mover.movePhase(Team.DEFENDERS);
            record(mover, validator, 2 * t, prev, next, trajectory, problems);
            swap = prev;
            prev = next;
            next = swap;
            if (afterStep != null) {
                afterStep.accept(t);
            }
        }
        long simulationNanos = System.nanoTime() - t1;
        long cpu2 = threadCpu();
        long simulationCpuNanos = cpu1 < 0 || cpu2 < 0 ? -1 : cpu2 - cpu1;

        side.headForTargets(arrivalStep, mover); // objective 3 measures to the targets, not to waypoints
        long distanceSum = RunResult.finalDistanceSum(arrivalStep, map.cells(), mover::staticDistanceToGoal);
        long captured = RunResult.capturedSteps(arrivalStep, steps);
        // counted before release: the pooled search goes to the next run on this map, and counts on there
        long searches = mover.searches();
        long expansions = mover.expansions();
        long failed = mover.failedSearches();
        mover.release();
        validator.release();
        return new RunResult(instance, strategy.name(), seed, allocation, arrived, arrivalStep, prev, distanceSum,
                captured, trajectory, allocationNanos, simulationNanos, searches, expansions,
                side.strategy.name(), side.targets.clone(), side.strategy.explanation(), failed, reallocations, reallocationNanos,
                simulationCpuNanos);
    }

    private static void record(Mover mover, RunValidator validator, int frame, int[] prev, int[] next,
            Trajectory trajectory, List<String> problems) {
        mover.copyCells(next);
        validator.checkPhase(frame, prev, next, problems);
        if (!problems.isEmpty()) {
            throw new IllegalStateException("the mover broke a rule: " + problems.get(0));
        }
        if (trajectory != null) {
            trajectory.add(next);
        }
    }

    /** The current thread's CPU time in ns, or -1 where the JVM does not measure it (for benchmarks only). */
    private static long threadCpu() {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        return mx.isCurrentThreadCpuTimeSupported() ? mx.getCurrentThreadCpuTime() : -1;
    }

    private static int[] slice(int[] a, int from, int to) {
        return java.util.Arrays.copyOfRange(a, from, to);
    }

    private void checkGoals(int[] goals, int n, GridMap map, String what) {
        if (goals.length != n) {
            throw new IllegalStateException(strategy.name() + " " + what + ": " + goals.length + " goals for " + n + " defenders");
        }
        for (int d = 0; d < n; d++) {
            int g = goals[d];
            if (g < 0 || g >= map.cells() || !map.isPassable(g)) {
                throw new IllegalStateException(strategy.name() + " " + what + ": defender " + d + " sent to a blocked or off-map cell " + g);
            }
        }
        // sorting, not a per-cell array: multi-stage reallocates every step and maps may be large
        int[] sorted = goals.clone();
        java.util.Arrays.sort(sorted);
        for (int i = 1; i < n; i++) {
            if (sorted[i] == sorted[i - 1]) {
                throw new IllegalStateException(strategy.name() + " " + what + ": two defenders sent to " + map.format(sorted[i]));
            }
        }
    }
}
