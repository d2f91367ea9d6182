package org.areaprotection.sim;

import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * One concrete area-protection instance (docs/model.md §2): a map, each attacker's start and target, each
 * defender's start, and the number of steps T. Checked on construction: all starts distinct and
 * passable, targets distinct and passable, no start on a target. Arrays are copied in and out.
 */
public final class Instance {
    private final GridMap map;
    private final int[] attackerStarts;
    private final int[] attackerTargets;
    private final int[] defenderStarts;
    private final int steps;

    /**
     * @throws IllegalArgumentException naming the first rule broken
     */
    public Instance(GridMap map, int[] attackerStarts, int[] attackerTargets, int[] defenderStarts, int steps) {
        this.map = Objects.requireNonNull(map, "map");
        this.attackerStarts = Objects.requireNonNull(attackerStarts, "attackerStarts").clone();
        this.attackerTargets = Objects.requireNonNull(attackerTargets, "attackerTargets").clone();
        this.defenderStarts = Objects.requireNonNull(defenderStarts, "defenderStarts").clone();
        this.steps = steps;
        if (attackerStarts.length != attackerTargets.length) {
            throw new IllegalArgumentException(attackerStarts.length + " attacker starts but " + attackerTargets.length + " targets");
        }
        if (steps < 0) {
            throw new IllegalArgumentException("steps must not be negative, got " + steps);
        }
        int[] owner = new int[map.cells()];
        java.util.Arrays.fill(owner, -1);
        int m = attackerStarts.length;
        for (int i = 0; i < m + defenderStarts.length; i++) {
            int c = i < m ? attackerStarts[i] : defenderStarts[i - m];
            String who = i < m ? "attacker " + i : "defender " + (i - m);
            checkCell(c, who + "'s start");
            if (owner[c] >= 0) {
                throw new IllegalArgumentException(who + " starts on " + map.format(c) + ", where another agent starts");
            }
            owner[c] = i;
        }
        boolean[] isTarget = new boolean[map.cells()];
        for (int i = 0; i < m; i++) {
            int t = attackerTargets[i];
            checkCell(t, "attacker " + i + "'s target");
            if (isTarget[t]) {
                throw new IllegalArgumentException("attacker " + i + "'s target " + map.format(t) + " is another attacker's target too");
            }
            isTarget[t] = true;
            if (owner[t] >= 0) {
                throw new IllegalArgumentException("target " + map.format(t) + " lies on a start cell");
            }
        }
    }

    private void checkCell(int c, String what) {
        if (c < 0 || c >= map.cells()) {
            throw new IllegalArgumentException(what + " " + c + " is off the map");
        }
        if (!map.isPassable(c)) {
            throw new IllegalArgumentException(what + " " + map.format(c) + " is blocked");
        }
    }

    public GridMap map() {
        return map;
    }

    public int attackers() {
        return attackerStarts.length;
    }

    public int defenders() {
        return defenderStarts.length;
    }

    public int agents() {
        return attackerStarts.length + defenderStarts.length;
    }

    public int steps() {
        return steps;
    }

    public int attackerStart(int a) {
        return attackerStarts[a];
    }

    public int attackerTarget(int a) {
        return attackerTargets[a];
    }

    public int defenderStart(int d) {
        return defenderStarts[d];
    }

    public int[] attackerStarts() {
        return attackerStarts.clone();
    }

    public int[] attackerTargets() {
        return attackerTargets.clone();
    }

    public int[] defenderStarts() {
        return defenderStarts.clone();
    }

    /** Every agent's start: attackers in index order, then defenders (the order of plan files). */
    public int[] starts() {
        int[] s = new int[agents()];
        System.arraycopy(attackerStarts, 0, s, 0, attackerStarts.length);
        System.arraycopy(defenderStarts, 0, s, attackerStarts.length, defenderStarts.length);
        return s;
    }

    /** The same instance with another number of steps. */
    public Instance withSteps(int newSteps) {
        return new Instance(map, attackerStarts, attackerTargets, defenderStarts, newSteps);
    }
}
