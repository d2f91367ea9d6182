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
 * cells, then shortest; {@link AttackGrid#waysTo}), provided it passes fewer guarded cells and is at most
 * {@code detour.maxExtra} steps longer. The waypoint is the first cell of that way from which the rest of
 * it is a shortest way and no shortest way passes a guarded cell: the attacker walks there, then on to its
 * target as usual. An attacker blocked with a waypoint for {@code detour.every} phases drops it.
 *
 * <p>Cost per attacker whose way is guarded: one Dijkstra and one BFS over the map, O(cells log cells).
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
    private int detours;
    private final int[] nb = new int[4];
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
        for (int a = 0; a < view.attackers(); a++) {
            if (!view.arrived(a) && view.waypointOf(a) == AttackerView.NO_WAYPOINT) {
                consider(view, orders, a);
            }
        }
    }

    private void consider(AttackerView view, Orders orders, int a) {
        int target = view.targetOf(a);
        int from = view.attackerCell(a);
        int[] field = view.map().distances().to(target);
        int length = field[from];
        if (length == Integer.MAX_VALUE || length == 0) {
            return;
        }
        // guarded cells on the shortest way the field gives (lowest-numbered neighbour on ties)
        int guards = 0;
        for (int c = from; c != target;) {
            int k = view.map().neighbours(c, nb);
            int next = -1;
            for (int i = 0; i < k; i++) {
                if (field[nb[i]] == field[c] - 1 && (next < 0 || nb[i] < next)) {
                    next = nb[i];
                }
            }
            c = next;
            if (grid.isGuarded(c)) {
                guards++;
            }
        }
        if (guards == 0) {
            return;
        }
        long[] ways = grid.waysTo(target);
        long best = ways[from];
        long bestGuards = grid.guardsOf(best);
        long bestLength = best - bestGuards * view.map().cells();
        if (bestGuards >= guards || bestLength - length > maxExtra) {
            return;
        }
        // the waypoint: the first cell of the detour from which the rest of it is a shortest way and every
        // shortest way is unguarded (so the mover, whatever its tie-breaks, goes on unguarded)
        int[] guardedWay = grid.guardedWaysTo(target);
        int w = grid.nextOnWay(from);
        while (w >= 0 && w != target) {
            long rest = ways[w];
            if (grid.guardsOf(rest) == 0 && rest == field[w] && guardedWay[w] > field[w]) {
                break;
            }
            w = grid.nextOnWay(w);
        }
        if (w < 0) {
            return;
        }
        if (w == target) {
            return;
        }
        orders.via(a, w, target);
        detours++;
        if (explanation.size() < EXPLAINED) {
            explanation.add("step " + view.step() + ": attacker " + a + " at " + view.map().format(from) + " detours by "
                    + view.map().format(w) + " to " + view.map().format(target) + ": " + guards + " guarded cells on its "
                    + length + "-step way, " + bestGuards + " on the " + bestLength + "-step detour");
        }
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
