package org.areaprotection.sim;

import java.util.Optional;
import java.util.function.IntUnaryOperator;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.strategy.Allocation;

/**
 * The outcome of one run. {@code arrivalStep[a]} is the step at which attacker a arrived, or 0 if it
 * never did. The score is {@link #arrived()} (docs/model.md §3, lower is better for the defenders).
 *
 * @param strategy           the strategy's registry name
 * @param allocation         the defenders' goals chosen at t = 0, with the strategy's explanation
 * @param arrivalStep        per attacker, 1..T, or 0
 * @param finalCells         every agent's cell after step T, attackers first
 * @param finalDistanceSum   objective 3: the sum over attackers of the static-map distance from the final
 *                           cell to the target (0 for arrived attackers; unreachable counts as the map's
 *                           cell count)
 * @param capturedSteps      objective 4: the steps attackers spent on captured targets, the sum over
 *                           arrived attackers of T - arrivalStep + 1
 * @param trajectory         every frame, when the run was recorded
 * @param allocationNanos    wall time of the allocation at t = 0
 * @param simulationNanos    wall time of the T steps, reallocations included
 * @param searches           A* searches the movers ran
 * @param expansions         A* node expansions in those searches
 * @param attackerStrategy   the attackers' strategy's registry name ({@code fixed} for one-sided runs)
 * @param attackerTargets    per attacker, the target it was assigned at the end (the instance's for {@code fixed})
 * @param attackerExplanation the attackers' strategy's account of its re-planning
 * @param failedSearches     those searches that found no path, for benchmarks
 * @param reallocations      the steps at which the strategy gave the defenders new goals
 * @param reallocationNanos  wall time spent in the strategy's reallocation calls (part of simulationNanos)
 * @param simulationCpuNanos the running thread's CPU time of the T steps (-1 where the JVM cannot tell)
 */
public record RunResult(Instance instance, String strategy, long seed, Allocation allocation, int arrived,
        int[] arrivalStep, int[] finalCells, long finalDistanceSum, long capturedSteps, Trajectory trajectory,
        long allocationNanos, long simulationNanos, long searches, long expansions, String attackerStrategy,
        int[] attackerTargets, java.util.List<String> attackerExplanation, long failedSearches, int reallocations,
        long reallocationNanos, long simulationCpuNanos) {

    /** A one-sided run: {@code fixed} attackers on the instance's targets; no benchmark-only figures (0, 0, 0, -1). */
    public RunResult(Instance instance, String strategy, long seed, Allocation allocation, int arrived, int[] arrivalStep,
            int[] finalCells, long finalDistanceSum, long capturedSteps, Trajectory trajectory, long allocationNanos,
            long simulationNanos, long searches, long expansions) {
        this(instance, strategy, seed, allocation, arrived, arrivalStep, finalCells, finalDistanceSum, capturedSteps, trajectory,
                allocationNanos, simulationNanos, searches, expansions, "fixed", instance.attackerTargets(), java.util.List.of());
    }

    /** A result without the benchmark-only figures (failed searches, reallocations, CPU time: 0, 0, 0, -1). */
    public RunResult(Instance instance, String strategy, long seed, Allocation allocation, int arrived, int[] arrivalStep,
            int[] finalCells, long finalDistanceSum, long capturedSteps, Trajectory trajectory, long allocationNanos,
            long simulationNanos, long searches, long expansions, String attackerStrategy, int[] attackerTargets,
            java.util.List<String> attackerExplanation) {
        this(instance, strategy, seed, allocation, arrived, arrivalStep, finalCells, finalDistanceSum, capturedSteps, trajectory,
                allocationNanos, simulationNanos, searches, expansions, attackerStrategy, attackerTargets, attackerExplanation,
                0, 0, 0, -1);
    }

    /** Copies the arrays, so that the result does not change when the caller's arrays do. */
    public RunResult {
        arrivalStep = arrivalStep.clone();
        finalCells = finalCells.clone();
    }

    /**
     * Objective 4 of a run of {@code steps} steps, the one definition both simulations use: the sum over
     * arrived attackers ({@code arrivalStep[a] > 0}) of {@code steps - arrivalStep[a] + 1}. O(attackers).
     */
    public static long capturedSteps(int[] arrivalStep, int steps) {
        long captured = 0;
        for (int s : arrivalStep) {
            if (s > 0) {
                captured += steps - s + 1;
            }
        }
        return captured;
    }

    /**
     * Objective 3, the one definition both simulations use: the sum over attackers not arrived of
     * {@code distance.applyAsInt(a)}, the static-map distance from the final cell to the target, where
     * {@link DistanceFields#UNREACHABLE} counts as {@code cells}. O(attackers) calls of {@code distance}.
     */
    public static long finalDistanceSum(int[] arrivalStep, int cells, IntUnaryOperator distance) {
        long sum = 0;
        for (int a = 0; a < arrivalStep.length; a++) {
            if (arrivalStep[a] == 0) {
                int d = distance.applyAsInt(a);
                sum += d == DistanceFields.UNREACHABLE ? cells : d;
            }
        }
        return sum;
    }

    /** Per attacker, the step it arrived at, or 0; a copy (see {@link #arrivalStep(int)} for one entry). */
    @Override
    public int[] arrivalStep() {
        return arrivalStep.clone();
    }

    /** The step attacker {@code a} arrived at, or 0 if it never did. */
    public int arrivalStep(int a) {
        return arrivalStep[a];
    }

    /** Every agent's cell after step T, attackers first; a copy. */
    @Override
    public int[] finalCells() {
        return finalCells.clone();
    }

    /** The number of attackers that had arrived by the end of step {@code t}. */
    public int arrivedBy(int t) {
        int n = 0;
        for (int s : arrivalStep) {
            if (s > 0 && s <= t) {
                n++;
            }
        }
        return n;
    }

    public Optional<Trajectory> recorded() {
        return Optional.ofNullable(trajectory);
    }

    /** The {@code result ...} line printed by {@code run}. */
    public String summaryLine() {
        return "result arrived=" + arrived + " attackers=" + instance.attackers() + " defenders=" + instance.defenders()
                + " steps=" + instance.steps();
    }
}
