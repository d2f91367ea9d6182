package org.areaprotection.move;

import org.areaprotection.grid.GridMap;

/**
 * How the LRA* mover plays (docs/model.md §4 and the choices beyond it), with the defaults every committed result
 * was made with.
 *
 * @param repairAfter  phases an agent waits without advancing before a local repair (at least 1)
 * @param avoidSettled whether agents plan around team-mates standing on their own goals (true), or
 *                     through them as a literal reading of docs/model.md §4 would
 * @param fieldBudget  distinct goals times map cells up to which A* reads a BFS distance field per goal
 *                     (not negative); above it, the team field and Manhattan distance, or with
 *                     {@code lazyExact} the exact distances computed lazily
 * @param lazyExact    whether runs above the field budget still use the exact distance, computed lazily
 *                     (then the budget changes only memory and speed, never the moves)
 */
public record MoverSettings(int repairAfter, boolean avoidSettled, long fieldBudget, boolean lazyExact) {
    public static final int DEFAULT_REPAIR_AFTER = 3;
    /** Distinct goals times map cells up to which a BFS field per goal is kept (256 MB of ints). */
    public static final long DEFAULT_FIELD_BUDGET = 1L << 26;
    /** The settings of every committed result. */
    public static final MoverSettings DEFAULTS = new MoverSettings(DEFAULT_REPAIR_AFTER, true, DEFAULT_FIELD_BUDGET, false);

    public MoverSettings {
        if (repairAfter < 1) {
            throw new IllegalArgumentException("repairAfter must be at least 1, got " + repairAfter);
        }
        if (fieldBudget < 0) {
            throw new IllegalArgumentException("fieldBudget must not be negative, got " + fieldBudget);
        }
    }

    /** These settings with another {@code avoidSettled}. */
    public MoverSettings withAvoidSettled(boolean on) {
        return new MoverSettings(repairAfter, on, fieldBudget, lazyExact);
    }

    /** These settings with another field budget and lazy-exact choice. */
    public MoverSettings withHeuristic(long budget, boolean lazy) {
        return new MoverSettings(repairAfter, avoidSettled, budget, lazy);
    }

    /**
     * Whether a run with {@code distinctGoals} goals on {@code map} keeps one BFS distance field per goal
     * under these settings (goals times cells at most the field budget).
     */
    public boolean fieldPerGoal(GridMap map, int distinctGoals) {
        return (long) distinctGoals * map.cells() <= fieldBudget;
    }
}
