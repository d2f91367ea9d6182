package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;

/**
 * Greedy (docs/model.md §5): defenders in index order each take the nearest still-free target by static-map
 * shortest-path distance, ties to the lower cell index. Defenders beyond the number of targets go to the
 * free cells nearest the target area. O(n * m) lookups in cached distance fields.
 */
final class GreedyStrategy implements Strategy {
    static final String NAME = "greedy";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        GridMap map = view.map();
        int n = view.defenders();
        int m = view.targetCount();
        int[] goals = new int[n];
        boolean[] taken = new boolean[m];
        List<String> notes = new ArrayList<>();
        int assigned = Math.min(n, m);
        for (int d = 0; d < assigned; d++) {
            int start = view.defenderStart(d);
            int best = -1;
            int bestDist = 0;
            for (int t = 0; t < m; t++) {
                if (taken[t]) {
                    continue;
                }
                int dist = view.distance(start, view.target(t));
                // targets are sorted by cell, so strict '<' keeps the lower cell on ties
                if (best < 0 || Integer.compareUnsigned(dist, bestDist) < 0) {
                    best = t;
                    bestDist = dist;
                }
            }
            taken[best] = true;
            goals[d] = view.target(best);
            notes.add("defender " + d + " at " + map.format(start) + " -> target " + map.format(goals[d])
                    + " " + Goals.distanceNote(bestDist));
        }
        if (n > m) {
            boolean[] used = new boolean[map.cells()];
            for (int t = 0; t < m; t++) {
                used[view.target(t)] = true;
            }
            java.util.Arrays.fill(goals, m, n, -1);
            Goals.placeBeyondTargets(view, goals, used, notes);
        }
        return new Allocation(goals, notes);
    }
}
