package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;

/**
 * Strict greedy (docs/model.md §5): over all (defender, target) pairs, repeatedly take the pair of smallest
 * static-map shortest-path distance and remove that defender and that target; ties go to the lower
 * defender index, then the lower target cell. Unreachable pairs come last
 * ({@link org.areaprotection.grid.DistanceFields#UNREACHABLE} is the largest int). Defenders left over when the
 * targets run out go to the free cells nearest the target area.
 *
 * <p>Cost: n * m distance lookups in the cached fields and one sort of n * m primitive keys.
 */
final class StrictGreedyStrategy implements Strategy {
    static final String NAME = "strict-greedy";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        GridMap map = view.map();
        int n = view.defenders();
        int m = view.targetCount();
        if ((long) n * m > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("strict greedy supports at most 2^31 (defender, target) pairs, got " + n + " x " + m);
        }
        // key: distance in the high 32 bits, pair index d * m + t below; targets are sorted by cell, so
        // sorting the keys orders by (distance, defender, target cell) exactly as the strategy's contract asks
        long[] keys = new long[n * m];
        int k = 0;
        for (int t = 0; t < m; t++) {
            int[] field = map.distances().to(view.target(t));
            for (int d = 0; d < n; d++) {
                keys[d * m + t] = ((long) field[view.defenderStart(d)] << 32) | (d * m + t);
                k++;
            }
        }
        Arrays.sort(keys);
        int[] goals = new int[n];
        Arrays.fill(goals, -1);
        boolean[] targetTaken = new boolean[m];
        boolean[] used = new boolean[map.cells()];
        for (int t = 0; t < m; t++) {
            used[view.target(t)] = true;
        }
        List<String> notes = new ArrayList<>();
        int assigned = 0;
        int want = Math.min(n, m);
        for (int i = 0; i < k && assigned < want; i++) {
            int pair = (int) keys[i];
            int d = pair / m;
            int t = pair % m;
            if (goals[d] >= 0 || targetTaken[t]) {
                continue;
            }
            goals[d] = view.target(t);
            targetTaken[t] = true;
            assigned++;
            int dist = (int) (keys[i] >>> 32);
            notes.add("pair " + assigned + ": defender " + d + " at " + map.format(view.defenderStart(d)) + " -> target "
                    + map.format(goals[d]) + " " + Goals.distanceNote(dist));
        }
        Goals.placeBeyondTargets(view, goals, used, notes);
        return new Allocation(goals, notes);
    }
}
