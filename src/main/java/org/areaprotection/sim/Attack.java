package org.areaprotection.sim;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.attack.AttackerStrategy;
import org.areaprotection.attack.AttackerView;
import org.areaprotection.attack.Orders;
import org.areaprotection.grid.GridMap;
import org.areaprotection.move.Mover;

/**
 * The attackers' side of one run: the targets and waypoints the attackers head for, the view their
 * strategy plans from, and the checks on its orders. For a strategy that does not re-plan ({@code fixed})
 * it only holds the instance's targets, so the run is move for move the one-sided run. Orders are
 * applied through the mover's one seam for this, {@link Mover#setGoal}: a waypoint first, the
 * target once the waypoint is reached.
 */
final class Attack {
    final AttackerStrategy strategy;
    /** Per attacker, the target it is assigned now (arrival is standing on it after the attackers' phase). */
    final int[] targets;
    private final int[] waypoints;
    private final int[] stuck;
    private final int[] clock = new int[1];
    private final int[] cells;
    private final int[] sorted;
    private final boolean replans;
    private final GridMap map;
    private final int m;
    private final AttackerView view;
    private final Orders orders;

    /**
     * @param arrivalStep the simulation's live arrival steps, read by the view
     * @param rng         the attackers' own stream of the run's generator
     */
    Attack(AttackerStrategy strategy, GridMap map, Instance instance, int[] arrivalStep, SplittableRandom rng) {
        this.strategy = strategy;
        this.map = map;
        this.m = instance.attackers();
        this.targets = instance.attackerTargets();
        this.replans = strategy.replans();
        this.waypoints = new int[m];
        Arrays.fill(waypoints, AttackerView.NO_WAYPOINT);
        this.stuck = new int[m];
        this.cells = instance.starts();
        this.sorted = new int[m];
        this.orders = replans ? new Orders(targets) : null;
        this.view = replans ? new AttackerView(map, m, targets, cells, targets, waypoints, arrivalStep, stuck, clock) : null;
        if (replans) {
            strategy.start(view, rng);
        }
    }

    /** Before the attackers' phase of step t: the strategy re-plans from what the attackers see now. */
    void beforePhase(int t, int[] now, int[] arrivalStep, Mover mover) {
        if (!replans) {
            return;
        }
        clock[0] = t;
        System.arraycopy(now, 0, cells, 0, cells.length);
        strategy.replan(view, orders);
        if (orders.takeChanges() == 0) {
            return;
        }
        boolean changed = false;
        for (int a = 0; a < m; a++) {
            int target = orders.target(a);
            int waypoint = orders.waypoint(a);
            if (target == targets[a] && waypoint == waypoints[a]) {
                continue;
            }
            if (arrivalStep[a] > 0) {
                throw new IllegalStateException(strategy.name() + " at step " + t + ": re-planned attacker " + a + ", which has arrived");
            }
            if (!view.isTarget(target)) {
                throw new IllegalStateException(strategy.name() + " at step " + t + ": attacker " + a + " sent to " + map.format(target)
                        + ", which is not a target");
            }
            if (waypoint != AttackerView.NO_WAYPOINT && (waypoint < 0 || waypoint >= map.cells() || !map.isPassable(waypoint))) {
                throw new IllegalStateException(strategy.name() + " at step " + t + ": attacker " + a + " given a blocked or off-map waypoint");
            }
            targets[a] = target;
            waypoints[a] = waypoint;
            mover.setGoal(a, waypoint != AttackerView.NO_WAYPOINT ? waypoint : target);
            stuck[a] = 0;
            changed = true;
        }
        if (changed) {
            // one attacker per target, arrived ones included: so never a captured target either
            System.arraycopy(targets, 0, sorted, 0, m);
            Arrays.sort(sorted);
            for (int i = 1; i < m; i++) {
                if (sorted[i] == sorted[i - 1]) {
                    throw new IllegalStateException(strategy.name() + " at step " + t + ": two attackers sent to " + map.format(sorted[i]));
                }
            }
        }
    }

    /** After the attackers' phase: who stood still, and who reached its waypoint (then on to its target). */
    void afterPhase(int[] before, int[] after, int[] arrivalStep, Mover mover) {
        if (!replans) {
            return;
        }
        for (int a = 0; a < m; a++) {
            if (arrivalStep[a] > 0) {
                stuck[a] = 0;
                continue;
            }
            stuck[a] = after[a] == before[a] ? stuck[a] + 1 : 0;
            if (waypoints[a] != AttackerView.NO_WAYPOINT && after[a] == waypoints[a]) {
                waypoints[a] = AttackerView.NO_WAYPOINT;
                orders.waypointReached(a);
                mover.setGoal(a, targets[a]);
            }
        }
    }

    /** Points every attacker not arrived at its target again, for the end-of-run distances. */
    void headForTargets(int[] arrivalStep, Mover mover) {
        for (int a = 0; a < m; a++) {
            if (arrivalStep[a] == 0 && mover.goalOf(a) != targets[a]) {
                mover.setGoal(a, targets[a]);
            }
        }
    }
}
