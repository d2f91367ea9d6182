package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;

/**
 * Multi-stage allocation (beyond the paper): {@link MinCutStrategy}'s plan at t = 0, then new plans
 * during the run from what the defenders see.
 *
 * <p>Before every defenders' phase it watches the attackers' moves and, for every attacker and target,
 * counts the moves that did not bring the attacker closer to that target (on a grid every move changes
 * the distance by exactly one). The distances are exact BFS fields while targets x cells is at most
 * {@code multi-stage.fieldBudget}, Manhattan distances above it ({@link TargetDistances}). An attacker's likely targets are those within {@code multi-stage.slack} (default
 * 2) such moves of its most consistent one. It plans again
 * <ul>
 * <li>every {@code multi-stage.every} steps (default 10; 0: only on events),</li>
 * <li>when an attacker is inside the sealed area (the cut was bypassed) or stands on a cut cell,</li>
 * <li>when a defender bound for a cut cell has not moved for {@code multi-stage.stuck} steps (default
 *     3; then twice as long before it counts again, until it moves), or an
 *     attacker has taken the target a defender was heading for.</li>
 * </ul>
 * A new plan is the min-cut plan from the current cells: the attackers not standing on a target are the
 * sources (one on a target is taken to have arrived), the sinks are the free targets some attacker
 * likely aims at, and the race rule gives the defenders their one-phase head start
 * ({@code dD - 1 + margin < dA}, {@code multi-stage.raceMargin}, default 0; all four in {@link StrategySettings.MultiStage}). Defenders whose goal
 * is still a cell of the new plan keep it, so a sealed door stays sealed.
 *
 * <p>Deterministic (the generator is not used), so a run stays a pure function of instance, parameters
 * and seed. One instance per run: it keeps the run's history.
 */
final class MultiStageStrategy implements Strategy {
    static final String NAME = "multi-stage";

    private final int every;
    private final int stuck;
    private final int slack;
    private final int margin;
    private final long fieldBudget;

    private GridMap map;
    private int[] targets;
    private boolean[] isTarget;
    private TargetDistances targetDistances;
    private TargetRows targetRows; // null: learn reads targetDistances directly
    private int[] prevAttackers;
    private int[] prevDefenders;
    private int[] misses;
    private int[] moved; // learn's buffer: the attackers that moved this step
    private int[] still;
    private int[] patience;
    private boolean[] inside;
    private boolean[] onCut;
    private int plans;
    private int reusedPlans;
    /** The latest plan made during the run and what it was made from; null before the first. */
    private CutPlanner.Situation lastSituation;
    private CutPlanner.Plan lastPlan;
    /** The run's planner and buffers, reused by every plan: a replan allocates what it decides, not O(cells). */
    private CutPlanner planner;
    private int[] adoptQueue;
    private boolean[] seen; // cell marks, left all false between uses
    private List<String> lastNotes = List.of();

    /** A strategy with these settings (their ranges are checked by the record). */
    MultiStageStrategy(StrategySettings.MultiStage settings) {
        this.every = settings.every();
        this.stuck = settings.stuck();
        this.slack = settings.slack();
        this.margin = settings.raceMargin();
        this.fieldBudget = settings.fieldBudget();
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public boolean reallocates() {
        return true;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        map = view.map();
        targets = view.targets();
        isTarget = new boolean[map.cells()];
        for (int t : targets) {
            isTarget[t] = true;
        }
        targetDistances = TargetDistances.of(map, targets, fieldBudget);
        // the fields are a cache line per target and cell; Manhattan distances cost no memory access
        targetRows = targetDistances.exact() && targets.length > 0 && TargetRows.fits(map)
                ? new TargetRows(map, targetDistances, targets.length) : null;
        prevAttackers = view.attackerStarts();
        prevDefenders = view.defenderStarts();
        misses = new int[view.attackers() * targets.length];
        moved = new int[view.attackers()];
        still = new int[view.defenders()];
        patience = new int[view.defenders()];
        Arrays.fill(patience, stuck);
        inside = new boolean[map.cells()];
        onCut = new boolean[map.cells()];
        plans = 0;
        reusedPlans = 0;
        lastSituation = null;
        lastPlan = null;
        // multi-stage's fields are budgeted (multi-stage.fieldBudget: one per target at most), so its planner
        // adds none of its own to the map's cache: it keeps a few of its own for the run, bounded in memory
        planner = new CutPlanner(map, CutManning.Distances.OWN_FIELDS);
        if (targetDistances.exact() && planner.keepsOwnFields()) {
            // the targets' fields are already made for learning: the manning reads them, not fields of its own
            DistanceField[] fields = new DistanceField[targets.length];
            for (int j = 0; j < targets.length; j++) {
                fields[j] = targetDistances.field(j);
            }
            planner.lendFields(targets, fields);
        }
        adoptQueue = new int[map.cells()];
        seen = new boolean[map.cells()];
        CutPlanner.Plan plan = planner.plan(new CutPlanner.Situation(map, view.attackerStarts(), targets,
                view.defenderStarts(), null, 0, margin, new int[0]));
        adopt(plan);
        List<String> notes = new ArrayList<>();
        notes.add("stage 1 at t = 0; plans again " + (every > 0 ? "every " + every + " steps, " : "")
                + "when an attacker gets past the cut, or a defender is stuck for " + stuck + " steps");
        notes.addAll(plan.notes());
        lastNotes = List.copyOf(notes);
        return new Allocation(plan.goals(), notes, plan.groups());
    }

    @Override
    public int[] reallocate(Observation now) {
        if (map == null) {
            throw new IllegalStateException("reallocate before allocate");
        }
        int[] attackers = now.attackerCells();
        int[] defenders = now.defenderCells();
        int[] goals = now.defenderGoals();
        learn(attackers);
        String why = trigger(now.step(), attackers, defenders, goals);
        prevAttackers = attackers;
        prevDefenders = defenders;
        if (why == null) {
            return null;
        }
        int[] active = Arrays.stream(attackers).filter(c -> !isTarget[c]).toArray();
        if (active.length == 0) {
            return null;
        }
        int[] arrived = Arrays.stream(attackers).filter(c -> isTarget[c]).toArray();
        CutPlanner.Situation situation = new CutPlanner.Situation(map, active, likelyTargets(attackers), defenders,
                goals, 1, margin, arrived);
        CutPlanner.Plan plan;
        if (lastSituation != null && sameSituation(situation, lastSituation)) {
            plan = lastPlan; // a plan is a function of its situation: nothing moved, nothing to redo
            reusedPlans++;
        } else {
            plan = planner.plan(situation);
            adopt(plan);
            lastSituation = situation;
            lastPlan = plan;
        }
        plans++;
        List<String> notes = new ArrayList<>();
        notes.add("stage " + (plans + 1) + " at step " + now.step() + ": " + why);
        notes.addAll(plan.notes());
        lastNotes = List.copyOf(notes);
        return Arrays.equals(plan.goals(), goals) ? null : plan.goals();
    }

    /** Whether two situations of this run ask the same (map, head start and margin are the run's). */
    private static boolean sameSituation(CutPlanner.Situation a, CutPlanner.Situation b) {
        return Arrays.equals(a.attackers(), b.attackers()) && Arrays.equals(a.targets(), b.targets())
                && Arrays.equals(a.defenders(), b.defenders()) && Arrays.equals(a.currentGoals(), b.currentGoals())
                && Arrays.equals(a.occupied(), b.occupied());
    }

    /** Of {@link #replans}, those whose situation was the previous plan's, so that plan was taken again. */
    int reusedPlans() {
        return reusedPlans;
    }

    /** Plans made during the run so far (not counting the one at t = 0). */
    int replans() {
        return plans;
    }

    /** The explanation of the latest plan. */
    List<String> lastNotes() {
        return lastNotes;
    }

    /** Counts, per attacker that moved and target, a move that did not bring it closer. */
    private void learn(int[] attackers) {
        int k = targets.length;
        TargetDistances dist = targetDistances;
        int m = 0;
        for (int a = 0; a < attackers.length; a++) {
            if (prevAttackers[a] != attackers[a]) {
                moved[m++] = a; // attackers standing still (arrived, blocked) learn nothing
            }
        }
        for (int i = 0; i < m; i++) {
            int a = moved[i];
            int base = a * k;
            int from = targetRows == null ? -1 : targetRows.row(prevAttackers[a]);
            int to = from < 0 ? -1 : targetRows.row(attackers[a]);
            if (to >= 0) {
                char[] rows = targetRows.rows();
                for (int j = 0; j < k; j++) {
                    if (rows[to + j] >= rows[from + j]) {
                        misses[base + j]++;
                    }
                }
            } else {
                for (int j = 0; j < k; j++) {
                    if (dist.at(j, attackers[a]) >= dist.at(j, prevAttackers[a])) {
                        misses[base + j]++;
                    }
                }
            }
        }
    }

    /** The free targets within {@code slack} misses of some active attacker's most consistent target. */
    private int[] likelyTargets(int[] attackers) {
        int k = targets.length;
        boolean[] occupied = seen;
        for (int c : attackers) {
            occupied[c] = true;
        }
        boolean[] likely = new boolean[k];
        for (int a = 0; a < attackers.length; a++) {
            if (isTarget[attackers[a]]) {
                continue;
            }
            int best = Integer.MAX_VALUE;
            for (int j = 0; j < k; j++) {
                best = Math.min(best, misses[a * k + j]);
            }
            for (int j = 0; j < k; j++) {
                if (misses[a * k + j] <= (long) best + slack) {
                    likely[j] = true;
                }
            }
        }
        int n = 0;
        int[] out = new int[k];
        for (int j = 0; j < k; j++) {
            if (likely[j] && !occupied[targets[j]]) {
                out[n++] = targets[j];
            }
        }
        for (int c : attackers) {
            occupied[c] = false;
        }
        return Arrays.copyOf(out, n);
    }

    /**
     * Why to plan again now, or null. Also updates the stuck counters: a defender bound for a cut cell
     * that has not moved for its patience (at first {@code stuck} steps) calls for a plan once, and its
     * patience doubles until it moves again, so a crowd that stays jammed does not replan every step.
     * A defender whose goal an attacker has taken calls for one at once.
     */
    private String trigger(int step, int[] attackers, int[] defenders, int[] goals) {
        String why = null;
        boolean[] attacked = seen;
        for (int c : attackers) {
            attacked[c] = true;
        }
        for (int d = 0; d < defenders.length; d++) {
            if (defenders[d] != prevDefenders[d]) {
                still[d] = 0;
                patience[d] = stuck;
            } else if (defenders[d] != goals[d]) {
                still[d]++;
            }
            if (why != null) {
                continue;
            }
            if (attacked[goals[d]] && isTarget[goals[d]]) {
                why = "the goal " + map.format(goals[d]) + " of defender " + d + " is taken by an attacker";
            } else if (onCut[goals[d]] && still[d] >= patience[d]) {
                why = "defender " + d + " bound for cut cell " + map.format(goals[d]) + " stuck at "
                        + map.format(defenders[d]) + " for " + still[d] + " steps";
                patience[d] = (int) Math.min(1L << 20, 2L * patience[d]);
            }
        }
        for (int a = 0; a < attackers.length && why == null; a++) {
            int c = attackers[a];
            if (isTarget[c]) {
                continue; // taken to have arrived: frozen, no longer a threat
            }
            if (inside[c]) {
                why = "attacker " + a + " at " + map.format(c) + " is inside the sealed area";
            } else if (onCut[c]) {
                why = "attacker " + a + " stands on cut cell " + map.format(c);
            }
        }
        for (int c : attackers) {
            attacked[c] = false;
        }
        if (why == null && every > 0 && step % every == 0) {
            why = "every " + every + " steps";
        }
        return why;
    }

    /** Remembers the cut and the area it seals: cells from which a sealed target is reached without crossing it. */
    private void adopt(CutPlanner.Plan plan) {
        Arrays.fill(inside, false);
        Arrays.fill(onCut, false);
        for (int c : plan.cut()) {
            onCut[c] = true;
        }
        int[] queue = adoptQueue;
        int tail = 0;
        for (int t : plan.sealed()) {
            if (!onCut[t]) {
                inside[t] = true;
                queue[tail++] = t;
            }
        }
        int[] nb = new int[4];
        for (int head = 0; head < tail; head++) {
            int k = map.neighbours(queue[head], nb);
            for (int i = 0; i < k; i++) {
                int v = nb[i];
                if (!inside[v] && !onCut[v]) {
                    inside[v] = true;
                    queue[tail++] = v;
                }
            }
        }
    }
}
