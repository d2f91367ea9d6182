package org.areaprotection.sim;

import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.strategy.Allocation;
import org.areaprotection.strategy.DefenderView;
import org.areaprotection.strategy.Strategy;

/** A test strategy that sends each defender to a given cell (or leaves it where it starts). */
public record FixedGoals(int... goals) implements Strategy {
    /** Every defender stays on its start. */
    public static FixedGoals stay() {
        return new FixedGoals();
    }

    @Override
    public String name() {
        return "fixed";
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        int[] g = goals.length == 0 ? view.defenderStarts() : goals.clone();
        return new Allocation(g, List.of());
    }
}
