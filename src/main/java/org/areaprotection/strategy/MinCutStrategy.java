package org.areaprotection.strategy;

import java.util.SplittableRandom;

/**
 * Race-aware minimum cut (beyond the paper): the defenders hold a minimum vertex cut between the
 * attackers' starts and the targets, made only of cells some defender reaches strictly before the
 * nearest attacker. Target cells can always be held.
 *
 * <p>Race rule at t = 0: in every step the attackers move first, so a defender at distance dD stands
 * on a cell after the defenders' phase of step dD and the nearest attacker, at distance dA, after the
 * attackers' phase of step dA; the cell can be held iff {@code dD + margin < dA}
 * ({@code min-cut.raceMargin}, default 0, {@link StrategySettings.MinCut}; negative values accept cells the
 * defenders reach up to -margin steps late). Among the cheapest cuts the planner takes the narrowest
 * cells, then the cut nearest the targets. When sealing every target needs more cells than there are
 * defenders, it seals as many targets as it can (grown target by target, nearest the defenders first)
 * and says so in its explanation. Cut cells are manned by a matching that minimises the latest arrival;
 * remaining defenders go to open targets, then to sealed ones, closest pairs first. See
 * {@link CutPlanner}.
 *
 * <p>Deterministic: the generator is not used. The allocation's groups are the cut's 8-connected
 * pieces. Cost: two BFS, a max-flow on the split grid (int arrays, grown sink by sink), a BFS per cut
 * cell bounded by its deadline, and a small assignment problem; nothing is added to the map's distance
 * cache. About 0.1-0.3 s for 100 attackers on a 512 x 512 map (see README).
 */
final class MinCutStrategy implements Strategy {
    static final String NAME = "min-cut";

    private final int margin;

    MinCutStrategy(int margin) {
        this.margin = margin;
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        // the planner's per-cell buffers are the map's to lend: later runs on the map reuse them
        CutPlanner planner = view.map().scratch().take(CutPlanner.class, () -> new CutPlanner(view.map()));
        CutPlanner.Plan plan = planner.plan(new CutPlanner.Situation(view.map(), view.attackerStarts(), view.targets(),
                view.defenderStarts(), null, 0, margin, new int[0]));
        view.map().scratch().give(planner); // only after a plan that finished: its marks are clear again
        return new Allocation(plan.goals(), plan.notes(), plan.groups());
    }
}
