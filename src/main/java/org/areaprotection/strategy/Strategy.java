package org.areaprotection.strategy;

import java.util.SplittableRandom;

/**
 * A defenders' target-allocation strategy. One instance serves one run (the registry makes a new one per
 * run), so a strategy may keep state between {@link #allocate} and later {@link #reallocate} calls.
 *
 * <p>All randomness must come from the generator passed in, so a run stays a pure function of
 * (instance, strategy, parameters, seed).
 */
public interface Strategy {
    /** The registry name, e.g. {@code greedy}. */
    String name();

    /** Chooses the defenders' goals at t = 0. */
    Allocation allocate(DefenderView view, SplittableRandom rng);

    /**
     * Multi-stage hook, called before each defenders' phase with what the defenders see then. Returns new
     * goals (one per defender, injective) or {@code null} to keep the current ones. Single-stage
     * strategies, all of the paper's, keep the default.
     */
    default int[] reallocate(Observation now) {
        return null;
    }

    /** True for multi-stage strategies; the simulation calls {@link #reallocate} only for those. */
    default boolean reallocates() {
        return false;
    }
}
