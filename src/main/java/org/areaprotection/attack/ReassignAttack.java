package org.areaprotection.attack;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.assignment.MinCostAssignment;

/**
 * {@code reassign}: the attackers not yet arrived are matched anew to the targets not yet captured, by
 * minimum total distance on the map with the defenders' current cells and the arrived attackers as walls
 * (an exact assignment, {@link MinCostAssignment}). Pairs with no way around the walls cost more than any
 * pair with one, ranked among themselves by their distance on the static map, so they are matched last;
 * on equal cost an attacker keeps its target, so re-matching does not shuffle attackers for nothing.
 *
 * <p>When: at step 1; early, as soon as {@code reassign.blockedCount} attackers not yet arrived have
 * become blocked (stood still for {@code reassign.blockedAfter} phases; each counts once, when it has
 * just become blocked) since the last re-matching, but not before {@code reassign.minGap} steps after
 * it; and in any case {@code reassign.every} steps after the last one ({@code reassign.restart}; without
 * it at steps 1, 1 + every, 1 + 2 every, ...). The defaults (50 steps, 3 phases, 5 attackers, a gap of
 * 30) give at most five re-matchings in 150 steps: chosen on a sweep of the adversarial matrix (results/bench.md)
 * so that a two-sided run costs at most twice a one-sided one while this attacker still beats
 * {@code fixed} in most cells against every paper defence. The first rule of this strategy, re-matching
 * every 10 steps and whenever one attacker has just become blocked (42-117 re-matchings per run against
 * the paper's defences), is {@code reassign.every=10 reassign.blockedCount=1 reassign.minGap=1
 * reassign.restart=false}, move for move.
 *
 * <p>Cost of one re-matching with k attackers not yet arrived: a labelling of the map's components
 * around the walls, O(cells); one bit-parallel BFS ({@link WaveDistances}) from all the free targets
 * that some free attacker can reach at once, 64 per word, stopping once every free attacker has the
 * distance of every target of its component, O(words x cells) per level; and the assignment,
 * O(k^2 x targets), skipped when the matrix is the last one again. A re-matching whose inputs are the last
 * one's (every attacker's cell, target and arrival, every defender's cell) is not redone at all: it is a
 * function of them, so its orders are those already held (O(attackers + defenders) to check). Distances
 * are not kept from one matching to the next: in whole runs the walls (some defender, some arrival) had
 * changed before all but 16 of a greedy run's 5,435 per-target searches, so keeping them cost more than
 * it saved. Buffers are allocated once per run.
 */
final class ReassignAttack implements AttackerStrategy {
    static final String NAME = "reassign";
    static final Parameter EVERY = Parameter.integer("reassign.every", 50, 1, 1_000_000,
            "steps between re-matchings of attackers to free targets (one also at step 1)");
    static final Parameter BLOCKED_AFTER = Parameter.integer("reassign.blockedAfter", 3, 1, 1_000_000,
            "phases an attacker not yet arrived stands still before the attackers re-match early");
    static final Parameter BLOCKED_COUNT = Parameter.integer("reassign.blockedCount", 5, 1, 1_000_000,
            "attackers newly blocked since the last re-matching that make the attackers re-match early");
    static final Parameter RESTART = Parameter.bool("reassign.restart", true,
            "an early re-matching restarts the cadence: the next one comes reassign.every steps after it");
    static final Parameter MIN_GAP = Parameter.integer("reassign.minGap", 30, 1, 1_000_000,
            "fewest steps from one re-matching to an early one (newly blocked attackers wait for it)");
    static final List<Parameter> PARAMETERS = List.of(EVERY, BLOCKED_AFTER, BLOCKED_COUNT, MIN_GAP, RESTART);
    private static final int EXPLAINED = 12;

    private final int every;
    private final int blockedAfter;
    private final int blockedCount;
    private final boolean restart;
    private final int minGap;
    private int newlyBlocked;      // attackers that reached blockedAfter still phases since the last re-matching
    private int lastMatchStep;     // the step of the last re-matching, 0 before the first
    // the inputs of the last re-matching: per attacker its cell, target and arrival, per defender its cell
    private int[] lastAttackerCell = new int[0];
    private int[] lastTarget = new int[0];
    private boolean[] lastArrived = new boolean[0];
    private int[] lastDefenderCell = new int[0];
    private boolean lastInputs;
    private int repeats;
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
        this(EVERY.intValue(p), BLOCKED_AFTER.intValue(p), BLOCKED_COUNT.intValue(p), MIN_GAP.intValue(p), RESTART.booleanValue(p));
    }

    ReassignAttack(int every, int blockedAfter, int blockedCount, int minGap, boolean restart) {
        this.every = every;
        this.blockedAfter = blockedAfter;
        this.blockedCount = blockedCount;
        this.minGap = minGap;
        this.restart = restart;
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
        lastAttackerCell = new int[m];
        lastTarget = new int[m];
        lastArrived = new boolean[m];
        lastDefenderCell = new int[view.defenders()];
        lastInputs = false;
        newlyBlocked = 0;
        lastMatchStep = 0;
    }

    @Override
    public void replan(AttackerView view, Orders orders) {
        int t = view.step();
        boolean due = restart ? lastMatchStep == 0 || t - lastMatchStep >= every : (t - 1) % every == 0;
        // an attacker counts once, when it has just become blocked: one that stays blocked waits for the cadence
        for (int a = 0; a < view.attackers(); a++) {
            if (!view.arrived(a) && view.stuckPhases(a) == blockedAfter) {
                newlyBlocked++;
            }
        }
        if (due || newlyBlocked >= blockedCount && t - lastMatchStep >= minGap) {
            newlyBlocked = 0;
            lastMatchStep = t;
            if (sameInputs(view)) {
                // a re-matching is a function of these inputs: the same ones give the orders it gave last time, held now
                matchings++;
                repeats++;
                return;
            }
            rematch(view, orders);
        }
    }

    /**
     * Whether the walls, the free attackers' cells and targets and the free targets are those of the last
     * re-matching (every attacker's cell, target and arrival, every defender's cell as then), and records
     * them for the next call. O(attackers + defenders).
     */
    private boolean sameInputs(AttackerView view) {
        boolean same = lastInputs;
        for (int a = 0; a < view.attackers(); a++) {
            int cell = view.attackerCell(a);
            int target = view.targetOf(a);
            boolean arrived = view.arrived(a);
            same &= cell == lastAttackerCell[a] && target == lastTarget[a] && arrived == lastArrived[a];
            lastAttackerCell[a] = cell;
            lastTarget[a] = target;
            lastArrived[a] = arrived;
        }
        for (int d = 0; d < view.defenders(); d++) {
            int cell = view.defenderCell(d);
            same &= cell == lastDefenderCell[d];
            lastDefenderCell[d] = cell;
        }
        lastInputs = true;
        return same;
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

    /** Re-matchings so far, those not redone on the last inputs included; package-private for tests. */
    int matchings() {
        return matchings;
    }

    /** Of those, the ones not redone because their inputs were the last one's; package-private for tests. */
    int repeats() {
        return repeats;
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
        out.add("reassign: at step 1, " + (restart ? every + " steps after the last re-matching" : "every " + every + " steps")
                + " and once " + blockedCount + " attackers have become blocked (" + blockedAfter + " still phases) since the last, " + minGap
                + " steps after it at the soonest; min-total-distance matching of "
                + "free attackers to free targets around the defenders' cells; " + matchings + " matchings, " + changedTotal
                + " target changes in all; " + searches + " targets searched from; "
                + solvesSaved + " matchings found the last matrix again and kept its assignment, " + repeats
                + " had the last one's inputs and were not redone");
        out.addAll(explanation);
        return out;
    }
}
