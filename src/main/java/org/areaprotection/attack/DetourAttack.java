package org.areaprotection.attack;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.Parameter;
import org.areaprotection.Params;

/**
 * {@code detour}: at step 1 and every {@code detour.every} steps, each attacker not yet arrived and
 * without a waypoint looks at its shortest way on the static map; if that way passes a guarded cell (a
 * defender's current cell or one next to it), it takes the least-guarded way in instead (fewest guarded
 * cells, then shortest, to the nearest free target: {@link AttackGrid#waysTo}), provided it passes fewer
 * guarded cells and the way by the waypoint is at most {@code detour.maxExtra} steps longer. The waypoint
 * is the first cell of that way from which the rest of it is unguarded and no shortest way to the
 * attacker's own target passes a guarded cell: the attacker walks there, then on to its target as usual.
 * An attacker that found no better way looks again only once the defenders have moved. An attacker blocked with a waypoint for {@code detour.every} phases drops it.
 *
 * <p>Cost per look: per attacker, its shortest way from {@link StaticWays} (remembered between looks:
 * only the cells before it joins the last look's way are walked) and a count of its guarded cells; when
 * some attacker's way is guarded, one multi-source least-guarded search ({@link AttackGrid#startWaysTo}),
 * run only as far as the attackers asking need (O(cells) at most); and per attacker for which the
 * least-guarded way is better a walk along it that asks, cell by cell, whether a shortest way on to its
 * target is guarded ({@link AttackGrid#shortestWayGuarded}: a depth-first walk that stops at the first
 * guard, O(cells) at worst), given up as soon as the detour would be too long. The static distances are
 * read from the map's cached fields, never copied. Each of these savings gives the same answers as the
 * full computation.
 */
final class DetourAttack implements AttackerStrategy {
    static final String NAME = "detour";
    static final Parameter EVERY = Parameter.integer("detour.every", 5, 1, 1_000_000,
            "steps between looks at the attackers' ways for guarded cells (one also at step 1)");
    static final Parameter MAX_EXTRA = Parameter.integer("detour.maxExtra", 60, 0, 1_000_000,
            "most steps a detour may add to an attacker's shortest way");
    static final List<Parameter> PARAMETERS = List.of(EVERY, MAX_EXTRA);
    private static final int EXPLAINED = 12;

    private final int every;
    private final int maxExtra;
    private AttackGrid grid;
    private StaticWays ways;
    /** Per attacker, its target's distance field and that target (-1: none yet), so a look does not ask the map. */
    private org.areaprotection.grid.DistanceField[] fields;
    private int[] fieldTarget;
    /** Per attacker, the guard signature at its last look that found no detour (skip while it holds). */
    private long[] noDetourAt;
    private int[] freeTargets;
    private boolean waysReady;
    private int detours;
    private final List<String> explanation = new ArrayList<>();

    DetourAttack(Params p) {
        this(EVERY.intValue(p), MAX_EXTRA.intValue(p));
    }

    DetourAttack(int every, int maxExtra) {
        this.every = every;
        this.maxExtra = maxExtra;
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public void start(AttackerView view, SplittableRandom rng) {
        grid = new AttackGrid(view.map());
        ways = new StaticWays(view.map(), view.attackers());
        fields = new org.areaprotection.grid.DistanceField[view.attackers()];
        fieldTarget = new int[view.attackers()];
        java.util.Arrays.fill(fieldTarget, -1);
        noDetourAt = new long[view.attackers()];
        freeTargets = new int[view.attackers()];
    }

    @Override
    public void replan(AttackerView view, Orders orders) {
        int t = view.step();
        for (int a = 0; a < view.attackers(); a++) {
            if (!view.arrived(a) && view.waypointOf(a) != AttackerView.NO_WAYPOINT && view.stuckPhases(a) >= every) {
                orders.send(a, view.targetOf(a)); // the detour is shut too: straight on
            }
        }
        if ((t - 1) % every != 0) {
            return;
        }
        grid.guardAround(view);
        // where the defenders stand, as one number: an attacker that found no better way in looks again
        // only when they have moved (or when it is stuck), so defenders holding still cost nothing
        long signature = 1;
        for (int d = 0; d < view.defenders(); d++) {
            signature = signature * 1_000_003L + view.defenderCell(d);
        }
        signature |= 1; // never 0, the value of "not looked yet"
        waysReady = false;
        for (int a = 0; a < view.attackers(); a++) {
            if (!view.arrived(a) && view.waypointOf(a) == AttackerView.NO_WAYPOINT
                    && (noDetourAt[a] != signature || view.stuckPhases(a) >= every)) {
                noDetourAt[a] = consider(view, orders, a) ? 0 : signature;
            }
        }
    }

    /**
     * The least cost of a way from {@code cell} into the free targets ({@link AttackGrid#wayCost}): the
     * search starts at most once per look, when first needed, and runs only as far as the cells asked.
     */
    private long wayIn(AttackerView view, int cell) {
        if (!waysReady) {
            int k = 0;
            for (int a = 0; a < view.attackers(); a++) {
                if (!view.arrived(a)) {
                    freeTargets[k++] = view.targetOf(a);
                }
            }
            grid.startWaysTo(freeTargets, k);
            waysReady = true;
        }
        return grid.wayCost(cell);
    }

    /** Sends attacker a by a detour if one is better; returns whether it did. */
    private boolean consider(AttackerView view, Orders orders, int a) {
        int target = view.targetOf(a);
        int from = view.attackerCell(a);
        if (grid.isGuarded(target)) {
            // every shortest way ends on the target, so none from any waypoint is unguarded: the search
            // below would find no waypoint (its own answer, not a new rule: it would answer no as well)
            return false;
        }
        if (fieldTarget[a] != target) { // the map's cached field, read-only, no copy; held for the run
            fields[a] = view.map().distances().field(target);
            fieldTarget[a] = target;
        }
        org.areaprotection.grid.DistanceField field = fields[a];
        int length = ways.wayFrom(a, from, target, field);
        if (length == Integer.MAX_VALUE || length == 0) {
            return false;
        }
        // guarded cells on the shortest way the field gives (lowest-numbered neighbour on ties)
        int guards = 0;
        for (int d = 0; d < length; d++) {
            if (grid.isGuarded(ways.cell(a, d))) {
                guards++;
            }
        }
        if (guards == 0) {
            return false;
        }
        long inFrom = wayIn(view, from);
        if (inFrom == Long.MAX_VALUE || grid.guardsOf(inFrom) >= guards) {
            return false;
        }
        // the waypoint: the first cell of the least-guarded way in from which the rest of that way is
        // unguarded and no shortest way to the attacker's own target passes a guarded cell (so the mover,
        // whatever its tie-breaks, goes on unguarded)
        grid.forgetShortestWays(); // another target than the last attacker's
        int walked = 1;
        int w = grid.nextOnWay(from);
        while (w >= 0) {
            // a waypoint here or further on makes the detour at least this long (each step on the way adds
            // one and takes at most one off the distance on), so past the limit there is none to take
            if (field.at(w) != Integer.MAX_VALUE && walked + (long) field.at(w) - length > maxExtra) {
                return false;
            }
            long inW = wayIn(view, w);
            if (grid.guardsOf(inW) == 0 && field.at(w) != Integer.MAX_VALUE && !grid.shortestWayGuarded(w, field)) {
                break;
            }
            if (inW == 0) {
                return false; // reached a target of the area without finding one
            }
            w = grid.nextOnWay(w);
            walked++;
        }
        if (w < 0 || w == target || field.at(w) == Integer.MAX_VALUE) {
            return false;
        }
        long detourGuards = grid.guardsOf(inFrom);
        long detourLength = walked + (long) field.at(w);
        if (detourLength - length > maxExtra) {
            return false;
        }
        orders.via(a, w, target);
        detours++;
        if (explanation.size() < EXPLAINED) {
            explanation.add("step " + view.step() + ": attacker " + a + " at " + view.map().format(from) + " detours by "
                    + view.map().format(w) + " to " + view.map().format(target) + ": " + guards + " guarded cells on its "
                    + length + "-step way, " + detourGuards + " on the " + detourLength + "-step detour");
        }
        return true;
    }

    @Override
    public List<String> explanation() {
        List<String> out = new ArrayList<>();
        out.add("detour: every " + every + " steps, attackers whose shortest way passes next to a defender take the "
                + "least-guarded way in (at most " + maxExtra + " steps longer); " + detours + " detours");
        out.addAll(explanation);
        return out;
    }
}
