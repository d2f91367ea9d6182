package org.areaprotection.sim;

import java.util.Objects;
import java.util.SplittableRandom;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;

/**
 * Draws instances from a placement (docs/model.md §6): attacker starts, then defender starts, then targets, each
 * uniformly without repetition from the passable cells of its rectangle that are still unused, so no two
 * starts coincide and no start lies on a target. Attacker i aims at the i-th target drawn. A pure
 * function of (map, placement, counts, steps, seed).
 */
public final class InstanceGenerator {
    private InstanceGenerator() {
    }

    /**
     * @throws InputException when a rectangle is off the map or has too few free cells for its agents
     */
    public static Instance generate(GridMap map, Placement placement, int attackers, int defenders, int steps, long seed) {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(placement, "placement");
        if (attackers < 0 || defenders < 0) {
            throw new InputException("agent counts must not be negative (attackers " + attackers + ", defenders " + defenders + ")");
        }
        if (steps < 0) {
            throw new InputException("steps must not be negative, got " + steps);
        }
        SplittableRandom rng = new SplittableRandom(seed);
        boolean[] used = new boolean[map.cells()];
        int[] a = draw(map, placement.attackers(), attackers, used, rng, "attacker area", "attackers");
        int[] d = draw(map, placement.defenders(), defenders, used, rng, "defender area", "defenders");
        int[] t = draw(map, placement.targets(), attackers, used, rng, "target area", "targets");
        return new Instance(map, a, t, d, steps);
    }

    /**
     * Draws {@code n} defender cells uniformly, without repetition, from the area's free cells that the
     * attackers of {@code attackersOnly} neither start on nor aim at, with the seed's generator: the
     * defenders of an instance whose attackers come from a file.
     *
     * @param flag how the area is named in messages (the command-line flag that gave it)
     * @throws InputException when the area is off the map or has too few free cells
     */
    public static int[] drawDefenders(Instance attackersOnly, Rect area, int n, long seed, String flag) {
        GridMap map = attackersOnly.map();
        if (!area.fits(map)) {
            throw new InputException(flag + " " + area + " is off the map (" + map.width() + " x " + map.height()
                    + ": x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        boolean[] used = new boolean[map.cells()];
        for (int a = 0; a < attackersOnly.attackers(); a++) {
            used[attackersOnly.attackerStart(a)] = true;
            used[attackersOnly.attackerTarget(a)] = true;
        }
        int[] free = area.freeCells(map);
        int k = unused(free, used);
        if (k < n) {
            throw new InputException(flag + " " + area + " has " + k + " free cells besides the attackers' starts"
                    + " and targets, too few for " + n + " defenders");
        }
        return pick(free, k, n, used, new SplittableRandom(seed));
    }

    private static int[] draw(GridMap map, Rect rect, int count, boolean[] used, SplittableRandom rng, String what, String agents) {
        if (!rect.fits(map)) {
            throw new InputException(what + " " + rect + " is off the map (" + map.width() + " x " + map.height()
                    + ", x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        int[] free = rect.freeCells(map);
        int n = unused(free, used);
        if (n < count) {
            throw new InputException(what + " " + rect + " has " + n + " free cells, too few for " + count + " " + agents);
        }
        return pick(free, n, count, used, rng);
    }

    /** Moves the cells not yet used to the front of {@code free}; how many there are. */
    private static int unused(int[] free, boolean[] used) {
        int n = 0;
        for (int c : free) {
            if (!used[c]) {
                free[n++] = c;
            }
        }
        return n;
    }

    /** {@code count} of the first {@code n} cells, uniformly without repetition (a partial Fisher-Yates), marked used. */
    private static int[] pick(int[] free, int n, int count, boolean[] used, SplittableRandom rng) {
        int[] out = new int[count];
        for (int i = 0; i < count; i++) {
            int j = i + rng.nextInt(n - i);
            int tmp = free[i];
            free[i] = free[j];
            free[j] = tmp;
            out[i] = free[i];
            used[free[i]] = true;
        }
        return out;
    }
}
