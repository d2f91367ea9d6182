package org.areaprotection.attack;

import java.util.Objects;

/**
 * The attackers' orders: per attacker the target it heads for and an optional waypoint it visits first.
 * The simulation fills it with the current orders before each {@link AttackerStrategy#replan} and reads
 * it back after; a strategy changes it only through {@link #send} and {@link #via}. Not thread-safe.
 */
public final class Orders {
    private final int[] targets;
    private final int[] waypoints;
    private int changes;

    /** Orders for {@code attackers} attackers, every waypoint {@link AttackerView#NO_WAYPOINT}. */
    public Orders(int[] initialTargets) {
        this.targets = Objects.requireNonNull(initialTargets, "initialTargets").clone();
        this.waypoints = new int[targets.length];
        java.util.Arrays.fill(waypoints, AttackerView.NO_WAYPOINT);
    }

    public int attackers() {
        return targets.length;
    }

    public int target(int a) {
        return targets[a];
    }

    public int waypoint(int a) {
        return waypoints[a];
    }

    /** Sends attacker {@code a} straight to {@code target}. */
    public void send(int a, int target) {
        via(a, AttackerView.NO_WAYPOINT, target);
    }

    /** Sends attacker {@code a} to {@code waypoint} first, then to {@code target}. */
    public void via(int a, int waypoint, int target) {
        if (targets[a] != target || waypoints[a] != waypoint) {
            targets[a] = target;
            waypoints[a] = waypoint;
            changes++;
        }
    }

    /** Number of orders changed since the count was last taken (and resets it). */
    public int takeChanges() {
        int c = changes;
        changes = 0;
        return c;
    }

    /** Clears a reached waypoint (the simulation's part). */
    public void waypointReached(int a) {
        waypoints[a] = AttackerView.NO_WAYPOINT;
    }
}
