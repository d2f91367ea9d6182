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
 * @param instance   builds the instance for a seed; must be a pure function of the seed
 */
public record Job(String map, String placement, String ratio, int attackers, int defenders, String strategy, long seed,
        int steps, Params params, LongFunction<Instance> instance) {
    public Job {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(placement, "placement");
        Objects.requireNonNull(ratio, "ratio");
        Objects.requireNonNull(strategy, "strategy");
        Objects.requireNonNull(params, "params");
        Objects.requireNonNull(instance, "instance");
    }

    /** The identifying columns, joined as they appear in a CSV row. */
    public String key() {
        return ResultsCsv.key(map, placement, ratio, attackers, defenders, strategy, seed, steps);
    }
}
