package org.areaprotection.move;

import java.util.List;
import org.areaprotection.Parameter;

/**
 * The run parameters of the mover ({@code move.*}), declared once: key, type, default, range and help.
 * The simulation reads them from a run's parameters in one place ({@link #settings}) and builds the
 * mover from the resulting {@link MoverSettings}, whose defaults these declarations take.
 */
public final class MoverParameters {
    /** Phases an agent waits before a local repair. */
    public static final Parameter REPAIR_AFTER = Parameter.integer("move.repairAfter", MoverSettings.DEFAULTS.repairAfter(), 1, 1_000_000,
            "phases an agent that has not advanced waits before it replans around the agents in its way");
    /** Whether agents plan around team-mates standing on their goals, or through them as a literal reading of docs/model.md §4 would. */
    public static final Parameter AVOID_SETTLED = Parameter.bool("move.avoidSettled", MoverSettings.DEFAULTS.avoidSettled(),
            "agents plan around team-mates standing on their goals; false plans through them (the literal reading)");
    /**
     * Distinct goals times map cells up to which the mover keeps a BFS distance field per goal; above it
     * A* uses the team field and Manhattan distance, or with {@link #LAZY_EXACT} the exact distances
     * computed lazily.
     */
    public static final Parameter FIELD_BUDGET = Parameter.integer("move.fieldBudget", MoverSettings.DEFAULTS.fieldBudget(), 0,
            Long.MAX_VALUE, "goals x cells up to which A* reads a BFS field per goal (2^26: 256 MB of fields)");
    /** Whether runs above the field budget still use the exact distance, computed lazily. */
    public static final Parameter LAZY_EXACT = Parameter.bool("move.lazyExact", MoverSettings.DEFAULTS.lazyExact(),
            "runs above the field budget use exact distances computed lazily instead of team field + Manhattan");

    /** Every mover parameter, in the order of the README's table. */
    public static final List<Parameter> ALL = List.of(REPAIR_AFTER, AVOID_SETTLED, FIELD_BUDGET, LAZY_EXACT);

    private MoverParameters() {
    }

    /**
     * The mover's settings from a run's parameters, each absent key at its default.
     *
     * @throws org.areaprotection.InputException for a value of the wrong type or range
     */
    public static MoverSettings settings(org.areaprotection.Params p) {
        return new MoverSettings(REPAIR_AFTER.intValue(p), AVOID_SETTLED.booleanValue(p), FIELD_BUDGET.longValue(p),
                LAZY_EXACT.booleanValue(p));
    }
}
