package org.areaprotection.strategy;

import java.util.List;
import java.util.Objects;

/**
 * A strategy's answer: one goal cell per defender (injective), an account of how it was reached in
 * words a user can follow ({@code run --explain}), and the groups of cells the strategy chose to hold
 * together (bottlenecks, cuts), which pictures outline. Checked by the simulation before use.
 */
public record Allocation(int[] goals, List<String> explanation, List<int[]> groups) {
    public Allocation {
        Objects.requireNonNull(goals, "goals");
        explanation = List.copyOf(Objects.requireNonNull(explanation, "explanation"));
        groups = List.copyOf(Objects.requireNonNull(groups, "groups"));
        goals = goals.clone();
    }

    public Allocation(int[] goals, List<String> explanation) {
        this(goals, explanation, List.of());
    }

    @Override
    public int[] goals() {
        return goals.clone();
    }

    public int goal(int defender) {
        return goals[defender];
    }
}
