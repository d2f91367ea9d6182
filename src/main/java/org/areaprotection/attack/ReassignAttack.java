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
 * <p>Cost of one re-matching with k attackers not yet arrived: a labelling of the map's components
 * around the walls, O(cells); one bit-parallel BFS ({@link WaveDistances}) from all the free targets
 * that some free attacker can reach at once, 64 per word, stopping once every free attacker has the
 * distance of every target of its component, O(words x cells) per level; and the assignment,
 * O(k^2 x targets), skipped when the matrix is the last one again. Distances are not kept from one
 * matching to the next: in whole runs the walls (some defender, some arrival) had changed before all
 * but 16 of a greedy run's 5,435 per-target searches, so keeping them cost more than it saved. Buffers are
 * allocated once per run. An attacker that stays blocked does not trigger re-matching again (only one
 * that has just become blocked).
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
    private int[] fromCell = new int[0];     // per free attacker, its cell
    private int[] fromComponent = new int[0];
    private int[] sourceCell = new int[0];   // the free targets some free attacker can reach
    private int[] sourceOf = new int[0];     // per free target, its index among those, or -1
    private int[] attackersIn = new int[0]; // component -> free attackers in it
    private org.areaprotection.grid.DistanceField[] staticField = new org.areaprotection.grid.DistanceField[0];
    private WaveDistances waves;
    private int[] distance = new int[0];   // free attacker x source: the distance around the walls
    private long searches;
    private long[] lastCost = new long[0]; // the last matrix solved, its rows and columns: match[] is its answer
    private int[] lastRowIds = new int[0];
    private int[] lastColumnIds = new int[0];
    private int lastRows = -1;
    private int lastColumns = -1;
    private int solvesSaved;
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
        lastCost = new long[cost.length];
        lastRowIds = new int[m];
        lastColumnIds = new int[m];
        captured = new boolean[m];
        fromCell = new int[m];
        sourceCell = new int[m];
        sourceOf = new int[m];
        fromComponent = new int[m];
        attackersIn = new int[view.map().cells()];
        staticField = new org.areaprotection.grid.DistanceField[m];
        waves = new WaveDistances(grid);
        distance = new int[cost.length];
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
        int m = view.attackers();
        int cells = view.map().cells();
        java.util.Arrays.fill(captured, 0, m, false);
        grid.clearWalls();
        for (int d = 0; d < view.defenders(); d++) {
            wall(view.defenderCell(d));
        }
        int k = 0;
        for (int a = 0; a < m; a++) {
            if (view.arrived(a)) {
                wall(view.attackerCell(a));
                captured[targetIndex(view, view.targetOf(a))] = true;
            } else {
                rows[k++] = a;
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
        // a target no free attacker can reach is no source of the BFS: every pair with it is cut off
        grid.labelComponents();
        for (int i = 0; i < k; i++) {
            fromCell[i] = view.attackerCell(rows[i]);
            fromComponent[i] = grid.component(fromCell[i]);
            attackersIn[fromComponent[i]]++;
        }
        int sources = 0;
        for (int j = 0; j < free; j++) {
            int in = grid.component(view.target(columns[j]));
            boolean reached = in >= 0 && attackersIn[in] > 0;
            sourceOf[j] = reached ? sources : -1;
            if (reached) {
                sourceCell[sources++] = view.target(columns[j]);
            }
        }
        waves.distances(sourceCell, sources, fromCell, k, distance);
        searches += sources;
        // reachable: 2d (+1 unless it is the attacker's target now); cut off: above all of those
        long cutOff = 2L * cells + 2;
        for (int j = 0; j < free; j++) {
            int target = view.target(columns[j]);
            int in = grid.component(target);
            int source = sourceOf[j];
            if (staticField[columns[j]] == null) {
                staticField[columns[j]] = view.map().distances().field(target);
            }
            org.areaprotection.grid.DistanceField around = staticField[columns[j]];
            for (int i = 0; i < k; i++) {
                int a = rows[i];
                long keep = view.targetOf(a) == target ? 0 : 1;
                long c;
                if (source >= 0 && fromComponent[i] == in) {
                    c = 2L * distance[i * sources + source] + keep;
                } else {
                    int s = around.at(view.attackerCell(a));
                    c = cutOff + 2L * (s == Integer.MAX_VALUE ? cells : s) + keep;
                }
                cost[i * free + j] = c;
            }
        }
        for (int i = 0; i < k; i++) {
            attackersIn[fromComponent[i]] = 0;
        }
        // the assignment is a function of the matrix: the same matrix as last time (attackers and defenders
        // standing where they stood, no target changed since) gives the same assignment, not solved again
        if (k != lastRows || free != lastColumns || !java.util.Arrays.equals(cost, 0, k * free, lastCost, 0, k * free)
                || !java.util.Arrays.equals(rows, 0, k, lastRowIds, 0, k) || !java.util.Arrays.equals(columns, 0, free, lastColumnIds, 0, free)) {
            solver.solve(cost, k, free, match);
            System.arraycopy(cost, 0, lastCost, 0, k * free);
            System.arraycopy(rows, 0, lastRowIds, 0, k);
            System.arraycopy(columns, 0, lastColumnIds, 0, free);
            lastRows = k;
            lastColumns = free;
        } else {
            solvesSaved++;
        }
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

    private void wall(int cell) {
        grid.wall(cell);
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
                + " target changes in all; " + searches + " targets searched from; "
                + solvesSaved + " matchings found the last matrix again and kept its assignment");
        out.addAll(explanation);
        return out;
    }
}
