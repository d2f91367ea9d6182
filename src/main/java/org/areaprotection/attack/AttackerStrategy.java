package org.areaprotection.attack;

import java.util.List;
import java.util.SplittableRandom;

/**
 * The attackers' side of the game, the mirror of {@link org.areaprotection.strategy.Strategy}. At t = 0
 * every attacker heads for the target the instance gives it; before each attackers' phase a strategy
 * that {@link #replans} may change, through {@link Orders}, which target each attacker not yet arrived
 * heads for and whether it goes by a waypoint first. It sees only an {@link AttackerView}: never the
 * defenders' goals. The simulation checks every order (targets from the target set, one attacker per
 * target, arrived attackers untouched) and throws {@link IllegalStateException} on a broken one.
 *
 * <p>One instance serves one run. All randomness must come from the generator given to {@link #start},
 * so a run stays a pure function of (instance, strategies, parameters, seed).
 */
public interface AttackerStrategy {
    /** The registry name, e.g. {@code reassign}. */
    String name();

    /** Called once at t = 0, before any phase. */
    default void start(AttackerView view, SplittableRandom rng) {
    }

    /**
     * Called before the attackers' phase of {@code view.step()} when {@link #replans}; writes changes
     * into {@code orders} (which holds the current targets and waypoints).
     */
    default void replan(AttackerView view, Orders orders) {
    }

    /** Whether {@link #replan} is called at all; {@code fixed} says no, so its runs are today's. */
    default boolean replans() {
        return true;
    }

    /** What the strategy did and why, for {@code run --explain}; read after the run. */
    default List<String> explanation() {
        return List.of();
    }
}
