package org.areaprotection.experiment;

import java.util.Objects;
import java.util.function.LongFunction;
import org.areaprotection.Params;
import org.areaprotection.sim.Instance;

/**
 * One run of an experiment: which cell of the matrix (map, placement, ratio), which strategy, which seed,
 * and how to build its instance from the seed. The key columns identify a row in the results CSV, which
 * is how {@code --resume} and {@code merge} recognise finished runs.
 *
 * @param map        the map's name in {@code maps/} (e.g. {@code orthogonal-rooms})
 * @param placement  {@code overlap}, {@code separated}, or a sweep's own name
 * @param ratio      |D|:|A| as typed, e.g. {@code 1:2}
 * @param strategy   the registry name of the strategy that plays the run
 * @param instance   builds the instance for a seed; must be a pure function of the seed
 * @param label      what the CSV's {@code strategy} column holds: the strategy's name, or for runs that
 *                   differ only in parameters (tuning) the name with the setting, e.g.
 *                   {@code bottleneck[radius=8]}; no comma, quote or line break
 * @param attackerStrategy the attackers' strategy of a two-sided run, or null for a one-sided run (the
 *                   attackers {@code fixed}, no {@code attacker_strategy} column)
 */
public record Job(String map, String placement, String ratio, int attackers, int defenders, String strategy, long seed,
        int steps, Params params, LongFunction<Instance> instance, String label, String attackerStrategy) {
    public Job {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(placement, "placement");
        Objects.requireNonNull(ratio, "ratio");
        Objects.requireNonNull(strategy, "strategy");
        Objects.requireNonNull(params, "params");
        Objects.requireNonNull(instance, "instance");
        Objects.requireNonNull(label, "label");
        if (label.isEmpty() || label.chars().anyMatch(c -> c == ',' || c == '"' || c == '\n' || c == '\r')) {
            throw new IllegalArgumentException("label must be non-empty without comma, quote or line break, got '" + label + "'");
        }
    }

    /** A one-sided job with a label. */
    public Job(String map, String placement, String ratio, int attackers, int defenders, String strategy, long seed,
            int steps, Params params, LongFunction<Instance> instance, String label) {
        this(map, placement, ratio, attackers, defenders, strategy, seed, steps, params, instance, label, null);
    }

    /** Whether the attackers have a strategy of their own (the row then has an {@code attacker_strategy}). */
    public boolean twoSided() {
        return attackerStrategy != null;
    }

    /** A job whose {@code strategy} column is the strategy's name. */
    public Job(String map, String placement, String ratio, int attackers, int defenders, String strategy, long seed,
            int steps, Params params, LongFunction<Instance> instance) {
        this(map, placement, ratio, attackers, defenders, strategy, seed, steps, params, instance, strategy);
    }

    /** The identifying columns, joined as they appear in a CSV row (the label in the strategy column). */
    public String key() {
        return ResultsCsv.key(this);
    }
}
