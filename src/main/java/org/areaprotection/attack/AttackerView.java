package org.areaprotection.attack;

import java.util.Arrays;
import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * What the attackers may know when they plan: the map, the set of targets, their own cells, targets and
 * arrivals, and the defenders' <em>current cells</em>. The defenders' goals, their strategy's groups
 * and its explanation are not reachable from here by construction: the view is built from cells only
 * (the mirror of {@link org.areaprotection.strategy.DefenderView}, which hides the attacker-to-target
 * mapping).
 *
 * <p>The simulation builds one view per run over arrays it updates before each attackers' phase, so
 * planning allocates nothing per step; a strategy reads it through the accessors (no array escapes) and
 * must not keep it beyond the run. All accessors are O(1) except {@link #isTarget} (O(log targets)).
 */
public final class AttackerView {
    /** The value of {@link #waypointOf} for an attacker heading straight for its target. */
    public static final int NO_WAYPOINT = -1;

    private final GridMap map;
    private final int attackers;
    private final int[] targets;     // sorted target cells
    private final int[] cells;       // every agent's cell, attackers first (live)
    private final int[] assigned;    // attacker -> its target (live)
    private final int[] waypoints;   // attacker -> waypoint or NO_WAYPOINT (live)
    private final int[] arrivalStep; // attacker -> step of arrival, 0 if not (live)
    private final int[] stuck;       // attacker -> its consecutive phases without moving (live)
    private final int[] clock;       // [0] = the step whose attackers' phase comes next (live)

    /**
     * A view over live arrays that the caller (the simulation) keeps up to date.
     *
     * @param targets the target set (any order; kept sorted)
     */
    public AttackerView(GridMap map, int attackers, int[] targets, int[] cells, int[] assigned, int[] waypoints,
            int[] arrivalStep, int[] stuck, int[] clock) {
        this.map = Objects.requireNonNull(map, "map");
        this.attackers = attackers;
        this.targets = Objects.requireNonNull(targets, "targets").clone();
        Arrays.sort(this.targets);
        this.cells = Objects.requireNonNull(cells, "cells");
        this.assigned = Objects.requireNonNull(assigned, "assigned");
        this.waypoints = Objects.requireNonNull(waypoints, "waypoints");
        this.arrivalStep = Objects.requireNonNull(arrivalStep, "arrivalStep");
        this.stuck = Objects.requireNonNull(stuck, "stuck");
        this.clock = Objects.requireNonNull(clock, "clock");
        if (attackers < 0 || attackers > cells.length || assigned.length != attackers || waypoints.length != attackers
                || arrivalStep.length != attackers || stuck.length != attackers || clock.length != 1
                || this.targets.length != attackers) {
            throw new IllegalArgumentException("view arrays do not match " + attackers + " attackers");
        }
    }

    public GridMap map() {
        return map;
    }

    /** The step (1..T) whose attackers' phase comes next. */
    public int step() {
        return clock[0];
    }

    public int attackers() {
        return attackers;
    }

    public int defenders() {
        return cells.length - attackers;
    }

    public int attackerCell(int a) {
        return cells[checkAttacker(a)];
    }

    /** The current cell of defender {@code d} (0-based among defenders): all the attackers see of them. */
    public int defenderCell(int d) {
        if (d < 0 || d >= defenders()) {
            throw new IndexOutOfBoundsException("defender " + d);
        }
        return cells[attackers + d];
    }

    /** The target attacker {@code a} is assigned now. */
    public int targetOf(int a) {
        return assigned[checkAttacker(a)];
    }

    /** Attacker {@code a}'s waypoint, or {@link #NO_WAYPOINT}. */
    public int waypointOf(int a) {
        return waypoints[checkAttacker(a)];
    }

    public boolean arrived(int a) {
        return arrivalStep[checkAttacker(a)] > 0;
    }

    /** Consecutive phases attacker {@code a} has not moved (0 after a move; arrived attackers count none). */
    public int stuckPhases(int a) {
        return stuck[checkAttacker(a)];
    }

    public int targetCount() {
        return targets.length;
    }

    /** The i-th target in increasing cell order. */
    public int target(int i) {
        return targets[i];
    }

    public boolean isTarget(int cell) {
        return Arrays.binarySearch(targets, cell) >= 0;
    }

    private int checkAttacker(int a) {
        if (a < 0 || a >= attackers) {
            throw new IndexOutOfBoundsException("attacker " + a);
        }
        return a;
    }
}
