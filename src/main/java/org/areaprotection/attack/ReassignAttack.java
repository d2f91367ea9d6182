package org.areaprotection.attack;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.assignment.MinCostAssignment;

/**
 * {@code reassign}: at step 1, every {@code reassign.every} steps, and when an attacker not yet arrived
 * has been blocked for {@code reassign.blockedAfter} phases, the attackers not yet arrived are matched
 * anew to the targets not yet captured, by minimum total distance on the map with the defenders' current
 * cells and the arrived attackers as walls (an exact assignment, {@link MinCostAssignment}). Pairs with no
 * way around the walls cost more than any pair with one, ranked among themselves by their distance on
 * the static map, so they are matched last; on equal cost an attacker keeps its target, so re-matching
 * does not shuffle attackers for nothing.
 *
 * <p>Cost of one re-matching with k attackers not yet arrived: k BFS over the map and the assignment's
 * O(k^3); a target's BFS is kept and reused while the walls are unchanged (when the fields fit 32 MB;
 * otherwise each BFS stops once it has reached every free attacker). Buffers are allocated once per run. An
 * attacker that stays blocked does not trigger re-matching again (only one that has just become blocked).
 */
final class ReassignAttack implements AttackerStrategy {
    static final String NAME = "reassign";
    static final Parameter EVERY = Parameter.integer("reassign.every", 10, 1, 1_000_000,
            "steps between re-matchings of attackers to free targets (one also at step 1)");
    static final Parameter BLOCKED_AFTER = Parameter.integer("reassign.blockedAfter", 3, 1, 1_000_000,
            "phases an attacker not yet arrived stands still before the attackers re-match early");
    static final List<Parameter> PARAMETERS = List.of(EVERY, BLOCKED_AFTER);
    private static final int EXPLAINED = 12;

    private final int every;
    private final int blockedAfter;
    private AttackGrid grid;
    private final MinCostAssignment solver = new MinCostAssignment();
    private int[] rows = new int[0];   // free attackers
    private int[] columns = new int[0]; // free targets
    private int[] match = new int[0];
    private long[] cost = new long[0];
    private boolean[] captured = new boolean[0];
    private int lastMatch = Integer.MIN_VALUE / 2;
    /**
     * Per target, its distances around the walls of the matching that computed them, reused while the
     * walls (defenders' cells, arrived attackers) are the same: defenders that hold their cells make
     * later re-matchings cost the assignment only. Null when the fields would not fit {@link #CACHE_INTS}.
     */
    private int[][] fields;
    private long[] fieldWalls;
    private static final long CACHE_INTS = 1L << 23; // 32 MB per run
    private int matchings;
    private int changedTotal;
    private final List<String> explanation = new ArrayList<>();

    ReassignAttack(Params p) {
        this(EVERY.intValue(p), BLOCKED_AFTER.intValue(p));
    }

    ReassignAttack(int every, int blockedAfter) {
        this.every = every;
        this.blockedAfter = blockedAfter;
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public void start(AttackerView view, SplittableRandom rng) {
        grid = new AttackGrid(view.map());
        int m = view.attackers();
        rows = new int[m];
        columns = new int[m];
        match = new int[m];
        cost = new long[(long) m * m > Integer.MAX_VALUE ? 0 : m * m];
        captured = new boolean[m];
        if ((long) m * grid.paddedCells() <= CACHE_INTS) {
            fields = new int[m][];
            fieldWalls = new long[m];
        }
    }

    @Override
    public void replan(AttackerView view, Orders orders) {
        int t = view.step();
        boolean due = (t - 1) % every == 0;
        // early only when an attacker has just become blocked: one that stays blocked waits for the cadence
        for (int a = 0; a < view.attackers() && !due; a++) {
            due = !view.arrived(a) && view.stuckPhases(a) == blockedAfter;
        }
        if (due) {
            rematch(view, orders);
        }
    }

    /** Matches the free attackers to the free targets; package-private for the benchmark and tests. */
    void rematch(AttackerView view, Orders orders) {
        lastMatch = view.step();
        int m = view.attackers();
        int cells = view.map().cells();
        java.util.Arrays.fill(captured, 0, m, false);
        grid.clearWalls();
        for (int d = 0; d < view.defenders(); d++) {
            grid.wall(view.defenderCell(d));
        }
        int k = 0;
        grid.clearSought();
        for (int a = 0; a < m; a++) {
            if (view.arrived(a)) {
                grid.wall(view.attackerCell(a));
                captured[targetIndex(view, view.targetOf(a))] = true;
            } else {
                rows[k++] = a;
                grid.seek(view.attackerCell(a));
            }
        }
        int free = 0;
        for (int i = 0; i < view.targetCount(); i++) {
            if (!captured[i]) {
                columns[free++] = i;
            }
        }
        if (k == 0) {
            return;
        }
        grid.prepareWalls();
        long walls = 1;
        for (int d = 0; d < view.defenders(); d++) {
            walls = walls * 1_000_003L + view.defenderCell(d);
        }
        for (int a = 0; a < m; a++) {
            walls = walls * 31 + (view.arrived(a) ? view.attackerCell(a) : -1);
        }
        walls |= 1; // never 0, the value of "no field yet"
        // reachable: 2d (+1 unless it is the attacker's target now); cut off: above all of those
        long cutOff = 2L * cells + 2;
        for (int j = 0; j < free; j++) {
            int target = view.target(columns[j]);
            int[] field = null;
            if (fields != null) {
                field = fields[columns[j]];
                if (field == null || fieldWalls[columns[j]] != walls) {
                    if (field == null) {
                        field = new int[grid.paddedCells()];
                        fields[columns[j]] = field;
                    }
                    grid.boundedDistancesFrom(target, Integer.MAX_VALUE); // the whole component: attackers move
                    grid.keepLast(field);
                    fieldWalls[columns[j]] = walls;
                }
            } else {
                grid.boundedDistancesFrom(target, k);
            }
            for (int i = 0; i < k; i++) {
                int a = rows[i];
                int from = view.attackerCell(a);
                long keep = view.targetOf(a) == target ? 0 : 1;
                long c;
                int d = field != null ? grid.at(field, from) : grid.reached(from);
                if (d != AttackGrid.UNREACHABLE) {
                    c = 2L * d + keep;
                } else {
                    int s = view.map().distances().between(from, target);
                    c = cutOff + 2L * (s == Integer.MAX_VALUE ? cells : s) + keep;
                }
                cost[i * free + j] = c;
            }
        }
        solver.solve(cost, k, free, match);
        int changed = 0;
        long total = 0;
        int cut = 0;
        for (int i = 0; i < k; i++) {
            int a = rows[i];
            int target = view.target(columns[match[i]]);
            long c = cost[i * free + match[i]];
            total += c / 2;
            if (c >= cutOff) {
                cut++;
            }
            if (orders.target(a) != target) {
                changed++;
            }
            orders.send(a, target);
        }
        matchings++;
        changedTotal += changed;
        if (explanation.size() < EXPLAINED && (changed > 0 || matchings == 1)) {
            explanation.add("step " + view.step() + ": matched " + k + " attackers to " + free + " free targets, " + changed
                    + " changed target, " + cut + " with no way around the defenders"
                    + (cut == 0 ? ", total distance " + total : ""));
        }
    }

    private static int targetIndex(AttackerView view, int cell) {
        int lo = 0;
        int hi = view.targetCount() - 1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            int v = view.target(mid);
            if (v < cell) {
                lo = mid + 1;
            } else if (v > cell) {
                hi = mid - 1;
            } else {
                return mid;
            }
        }
        throw new IllegalStateException("attacker assigned a cell that is not a target: " + cell);
    }

    @Override
    public List<String> explanation() {
        List<String> out = new ArrayList<>();
        out.add("reassign: every " + every + " steps and after " + blockedAfter + " blocked phases, min-total-distance matching of "
                + "free attackers to free targets around the defenders' cells; " + matchings + " matchings, " + changedTotal
                + " target changes in all");
        out.addAll(explanation);
        return out;
    }
}
