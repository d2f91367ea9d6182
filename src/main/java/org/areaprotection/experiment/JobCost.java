package org.areaprotection.experiment;

import java.util.Map;

/**
 * A rough guess at what a run costs, only to start the long runs of a batch first: with the longest runs
 * last, one worker finishes them while the others idle. The guess is agents x steps, weighted by the
 * strategy's typical CPU per run relative to greedy's on the paper's matrix (results/bench.md, "The
 * paper's matrix per strategy"; multi-stage replans, bottleneck and min-cut allocate with searches). It
 * decides when a run starts, never what it does: every run is a pure function of its job, and rows are
 * rewritten in canonical order at the end.
 */
final class JobCost {
    private static final Map<String, Double> WEIGHTS = Map.of(
            "random", 0.9,
            "greedy", 1.0,
            "strict-greedy", 1.2,
            "min-cut", 1.4,
            "bottleneck", 3.0,
            "multi-stage", 5.0);

    private JobCost() {
    }

    /** The guess for a job, in arbitrary units: larger means longer; O(1). */
    static double of(Job job) {
        double agents = (double) job.attackers() + job.defenders();
        return agents * job.steps() * WEIGHTS.getOrDefault(job.strategy(), 1.0);
    }
}
