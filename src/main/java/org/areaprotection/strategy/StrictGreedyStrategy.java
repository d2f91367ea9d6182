package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LayeredBfs;

/**
 * Strict greedy (docs/model.md §5): over all (defender, target) pairs, repeatedly take the pair of smallest
 * static-map shortest-path distance and remove that defender and that target; ties go to the lower
 * defender index, then the lower target cell. Unreachable pairs come last (in the same tie order).
 * Defenders left over when the targets run out go to the free cells nearest the target area.
 *
 * <p>The pairs are not all listed up front (that needs a distance field per target, 16 MB each on a
 * 2000 x 2000 map). Instead the allocation works in rounds of growing radius R = 16, 32, 64, ...: each
 * defender still without a target searches outwards from its start up to distance R ({@link LayeredBfs})
 * and lists its pairs with free targets within R; those pairs, sorted by (distance, defender, cell), are
 * taken as the one-shot rule would take them. That is exact: every pair of distance at most R is listed,
 * and a pair of distance above R is never needed before them. After the round every pair left has a
 * distance above R. A defender whose search ran out of cells (or met every free target) has listed all
 * the pairs it will ever have, and takes no further part until the unreachable pairs at the end.
 *
 * <p>Memory: the search's two int arrays and a byte array of the map's size, plus the pairs of a round
 * (at most defenders x targets, 16 bytes each). Time: the cells within each round's radius of each
 * defender still searching, summed over rounds.
 */
final class StrictGreedyStrategy implements Strategy {
    static final String NAME = "strict-greedy";
    static final int FIRST_RADIUS = 16;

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
        boolean[] used = Goals.targetMask(view);
        List<String> notes = new ArrayList<>();
        int want = Math.min(n, m);
        FreeTargets free = new FreeTargets(map, view.targets());
        Pairs pairs = new Pairs();
        boolean[] done = new boolean[n]; // listed every pair it has
        int[] assigned = {0};
        LayeredBfs bfs = map.scratch().take(LayeredBfs.class, () -> new LayeredBfs(map));
        try {
            long radius = FIRST_RADIUS;
            boolean searching = want > 0;
            while (searching && assigned[0] < want) {
                pairs.clear();
                searching = false;
                for (int d = 0; d < n; d++) {
                    if (goals[d] >= 0 || done[d]) {
                        continue;
                    }
                    done[d] = list(bfs, view.defenderStart(d), d, (int) Math.min(radius, Integer.MAX_VALUE), free, pairs);
                    searching |= !done[d];
                }
                pairs.sortByDistanceThenOrder();
                for (int i = 0; i < pairs.size() && assigned[0] < want; i++) {
                    int d = pairs.defender(i);
                    int c = pairs.cell(i);
                    if (goals[d] < 0 && free.freeAt(c)) {
                        take(view, map, d, c, pairs.distance(i), goals, free, notes, assigned);
                    }
                }
                radius *= 2;
            }
        } finally {
            map.scratch().give(bfs);
        }
        // unreachable pairs, by defender, then target cell
        for (int d = 0; d < n && assigned[0] < want; d++) {
            if (goals[d] < 0) {
                take(view, map, d, free.lowestFree(), DistanceFields.UNREACHABLE, goals, free, notes, assigned);
            }
        }
        Goals.placeBeyondTargets(view, goals, used, notes);
        return new Allocation(goals, notes);
    }

    private static void take(DefenderView view, GridMap map, int d, int cell, int dist, int[] goals, FreeTargets free,
            List<String> notes, int[] assigned) {
        goals[d] = cell;
        free.take(cell);
        assigned[0]++;
        notes.add("pair " + assigned[0] + ": defender " + d + " at " + map.format(view.defenderStart(d)) + " -> target "
                + map.format(cell) + " " + Goals.distanceNote(dist));
    }

    /**
     * Lists defender {@code d}'s pairs with free targets within {@code radius} of {@code start}, in order
     * of distance, then cell.
     *
     * @return whether the search saw every pair the defender has (it ran out of cells or met every free target)
     */
    private static boolean list(LayeredBfs bfs, int start, int d, int radius, FreeTargets free, Pairs pairs) {
        if (free.knownDry(start)) {
            return true;
        }
        bfs.start(start);
        int met = 0;
        while (true) {
            int first = pairs.size();
            for (int i = 0; i < bfs.layerSize(); i++) {
                int c = bfs.layerCell(i);
                if (free.freeAt(c)) {
                    pairs.add(bfs.distance(), d, c);
                    met++;
                }
            }
            pairs.sortCells(first); // a layer comes in discovery order
            if (met == free.count()) {
                return true;
            }
            if (bfs.distance() >= radius) {
                return false;
            }
            if (!bfs.nextLayer()) {
                if (met == 0) {
                    free.markDry(bfs);
                }
                return true;
            }
        }
    }

    /** The pairs of one round: parallel primitive arrays, grown by doubling. */
    private static final class Pairs {
        private int[] dist = new int[64];
        private int[] defender = new int[64];
        private int[] cell = new int[64];
        private long[] keys = new long[0];
        private int[] order = new int[0];
        private int size;

        void clear() {
            size = 0;
        }

        int size() {
            return size;
        }

        void add(int distance, int d, int c) {
            if (size == dist.length) {
                dist = Arrays.copyOf(dist, 2 * size);
                defender = Arrays.copyOf(defender, 2 * size);
                cell = Arrays.copyOf(cell, 2 * size);
            }
            dist[size] = distance;
            defender[size] = d;
            cell[size] = c;
            size++;
        }

        /** Sorts the cells of the entries from {@code from} on (all of one defender and one distance). */
        void sortCells(int from) {
            Arrays.sort(cell, from, size);
        }

        /**
         * Orders the entries by distance, keeping the listing order (defender, then cell) among equal
         * distances: one sort of primitive keys (distance, listing position).
         */
        void sortByDistanceThenOrder() {
            if (keys.length < size) {
                keys = new long[size];
            }
            for (int i = 0; i < size; i++) {
                keys[i] = ((long) dist[i] << 32) | i;
            }
            Arrays.sort(keys, 0, size);
            if (order.length < size) {
                order = new int[size];
            }
            for (int i = 0; i < size; i++) {
                order[i] = (int) keys[i];
            }
        }

        int distance(int i) {
            return dist[order[i]];
        }

        int defender(int i) {
            return defender[order[i]];
        }

        int cell(int i) {
            return cell[order[i]];
        }
    }
}
