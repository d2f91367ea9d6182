package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;

/**
 * Random allocation (docs/model.md §5, the paper's RND): defenders {@code 0..min(n,m)-1} in index order take the
 * targets in a uniformly random order drawn from the run's generator, so the goals are distinct targets
 * and a pure function of the seed. Defenders beyond the number of targets go to the free cells nearest the
 * target area. O(m) draws and no distance field
 * (only when n exceeds m, one BFS).
 */
final class RandomStrategy implements Strategy {
    static final String NAME = "random";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        GridMap map = view.map();
        int n = view.defenders();
        int m = view.targetCount();
        int[] goals = Goals.unassigned(n);
        List<String> notes = new ArrayList<>();
        int[] order = Goals.permutation(m, rng);
        boolean[] used = Goals.targetMask(view);
        for (int d = 0; d < Math.min(n, m); d++) {
            goals[d] = view.target(order[d]);
            notes.add("defender " + d + " at " + map.format(view.defenderStart(d)) + " -> random target " + map.format(goals[d]));
        }
        Goals.placeBeyondTargets(view, goals, used, notes);
        return new Allocation(goals, notes);
    }
}
