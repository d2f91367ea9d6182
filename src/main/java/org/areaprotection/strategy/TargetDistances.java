package org.areaprotection.strategy;

import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;

/**
 * The distance from a cell to each of a fixed list of targets, as multi-stage's learning step reads it
 * (it only compares the distances before and after a move).
 *
 * <p>{@link #of} chooses by size: while targets x cells is at most the budget
 * ({@code multi-stage.fieldBudget}), one exact BFS field per target (O(targets x cells) memory, O(1) per
 * query); above it the Manhattan distance, O(1) memory and per query. Manhattan is a lower bound of the
 * true distance, exact where a shortest path may go straight (an open map, as in the scale benchmark);
 * behind walls it can count a detour's first moves as approaching. Like the BFS distance it changes by
 * exactly one with every move, so the learning rule keeps its meaning.
 */
interface TargetDistances {
    /** The distance from {@code cell} to target number {@code j} of the list. */
    int at(int j, int cell);

    /** Whether every distance is an exact BFS distance (the field per target). */
    boolean exact();

    /** The exact field of target number {@code j} when {@link #exact()}, else null. */
    default DistanceField field(int j) {
        return null;
    }

    /**
     * Distances to {@code targets} on {@code map}: exact fields when {@code targets.length * cells <= budget},
     * else Manhattan. O(targets x cells) time and memory for the fields, O(targets) otherwise.
     *
     * @throws IllegalArgumentException for a negative budget
     */
    static TargetDistances of(GridMap map, int[] targets, long budget) {
        if (budget < 0) {
            throw new IllegalArgumentException("budget must not be negative, got " + budget);
        }
        if ((long) targets.length * map.cells() <= budget) {
            DistanceField[] fields = new DistanceField[targets.length];
            for (int j = 0; j < targets.length; j++) {
                fields[j] = map.distances().field(targets[j]);
            }
            return new TargetDistances() {
                @Override
                public int at(int j, int cell) {
                    return fields[j].at(cell);
                }

                @Override
                public boolean exact() {
                    return true;
                }

                @Override
                public DistanceField field(int j) {
                    return fields[j];
                }
            };
        }
        int w = map.width();
        int[] tx = new int[targets.length];
        int[] ty = new int[targets.length];
        for (int j = 0; j < targets.length; j++) {
            tx[j] = targets[j] % w;
            ty[j] = targets[j] / w;
        }
        return new TargetDistances() {
            @Override
            public int at(int j, int cell) {
                return Math.abs(cell % w - tx[j]) + Math.abs(cell / w - ty[j]);
            }

            @Override
            public boolean exact() {
                return false;
            }
        };
    }
}
