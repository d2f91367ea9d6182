package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * Greedy (docs/model.md §5): defenders in index order each take the nearest still-free target by static-map
 * shortest-path distance, ties to the lower cell index; a defender that reaches no free target takes the
 * free target of lowest cell index. Defenders beyond the number of targets go to the free cells nearest
 * the target area.
 *
 * <p>Each defender searches from its start towards the targets ({@link NearestTargets}: A* guided by the
 * distance to the nearest target of a set holding every free one, one multi-source BFS per allocation and
 * again when the searches grow wide) and stops once it has every free target of the nearest distance, so
 * the cost is the cells on near-shortest paths to the targets, not a distance field per target nor the
 * whole ball within that distance (what the layer-by-layer search it replaced cost; the answers are the
 * same, see OutwardSearchEquivalenceTest): memory is three int arrays of the map's size (the search's,
 * reused through the map's scratch pool), four bit sets and the search's stacks, whatever the number of
 * targets. A search that runs out of cells marks its component as holding no free target, so
 * the defenders after it there do not search again.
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
        List<String> notes = new ArrayList<>();
        int assigned = Math.min(n, m);
        FreeTargets free = new FreeTargets(map, view.targets());
        NearestTargets search = map.scratch().take(NearestTargets.class, () -> new NearestTargets(map));
        try {
            if (assigned > 0) {
                search.aim(view.targets());
            }
            for (int d = 0; d < assigned; d++) {
                int start = view.defenderStart(d);
                int best = -1;
                int bestDist = DistanceFields.UNREACHABLE;
                if (!free.knownDry(start)) {
                    search.reaimIfWide(free);
                    best = search.nearest(start, free);
                    if (best >= 0) {
                        bestDist = search.distance();
                    } else if (search.exhausted()) {
                        free.markDry(search);
                    }
                }
                if (best < 0) {
                    best = free.lowestFree(); // every free target is unreachable: the lowest cell, as for equal distances
                }
                free.take(best);
                goals[d] = best;
                notes.add("defender " + d + " at " + map.format(start) + " -> target " + map.format(goals[d])
                        + " " + Goals.distanceNote(bestDist));
            }
        } finally {
            search.reset(); // idle: no search's marks left
            map.scratch().give(search);
        }
        if (n > m) {
            java.util.Arrays.fill(goals, m, n, -1);
            Goals.placeBeyondTargets(view, goals, Goals.targetMask(view), notes);
        }
        return new Allocation(goals, notes);
    }
}
