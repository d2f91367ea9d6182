package org.areaprotection.strategy;

import java.util.Arrays;
import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * What the defenders may know when they allocate: the map, their own starts, the attackers' starts and
 * the set of target cells. The attacker-to-target mapping is not reachable from here by construction:
 * the targets are held sorted by cell index, so their order says nothing about which attacker aims where.
 * Arrays returned are copies.
 */
public final class DefenderView {
    private final GridMap map;
    private final int[] defenderStarts;
    private final int[] attackerStarts;
    private final int[] targets;

    public DefenderView(GridMap map, int[] defenderStarts, int[] attackerStarts, int[] targets) {
        this.map = Objects.requireNonNull(map, "map");
        this.defenderStarts = Objects.requireNonNull(defenderStarts, "defenderStarts").clone();
        this.attackerStarts = Objects.requireNonNull(attackerStarts, "attackerStarts").clone();
        this.targets = Objects.requireNonNull(targets, "targets").clone();
        Arrays.sort(this.targets);
    }

    public GridMap map() {
        return map;
    }

    public int defenders() {
        return defenderStarts.length;
    }

    public int attackers() {
        return attackerStarts.length;
    }

    public int defenderStart(int d) {
        return defenderStarts[d];
    }

    public int[] defenderStarts() {
        return defenderStarts.clone();
    }

    public int[] attackerStarts() {
        return attackerStarts.clone();
    }

    /** The target cells in increasing cell order. */
    public int[] targets() {
        return targets.clone();
    }

    public int targetCount() {
        return targets.length;
    }

    /** The i-th target in increasing cell order. */
    public int target(int i) {
        return targets[i];
    }

    /** Static-map shortest-path distance between two cells (cached BFS field towards {@code to}). */
    public int distance(int from, int to) {
        return map.distances().between(from, to);
    }
}
