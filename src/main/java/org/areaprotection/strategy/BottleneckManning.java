package org.areaprotection.strategy;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.BoundedBfs;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/** How {@link BottleneckStrategy} gives cells to defenders: a bottleneck's cells, then the leftovers. */
final class BottleneckManning {
    private BottleneckManning() {
    }

    /**
     * Gives B's cells to the nearest free defenders, the pair of smallest static distance first. The
     * defender chosen for a cell is among its |B| nearest free ones (fewer than |B| are taken before
     * it), so one BFS per cell stops after the layer in which it has met |B| free defenders; pairs it
     * did not reach count as farther than any it did.
     */
    /** @return the number of defenders given a cell: {@code cells.length} */
    static int assign(DefenderView view, BoundedBfs bfs, int[] cells, int[] goals, int free, List<String> notes) {
        GridMap map = view.map();
        int n = goals.length;
        int[] freeDefenders = new int[free];
        int[] freeStarts = new int[free];
        int nf = 0;
        for (int d = 0; d < n; d++) {
            if (goals[d] < 0) {
                freeStarts[nf] = view.defenderStart(d);
                freeDefenders[nf++] = d;
            }
        }
        // BFS from each cell on the static map until as many free defenders as cells are met (whole layers)
        bfs.members(freeStarts, nf);
        int[][] dist = new int[cells.length][nf];
        for (int i = 0; i < cells.length; i++) {
            Arrays.fill(dist[i], DistanceFields.UNREACHABLE);
            bfs.distances(cells[i], Integer.MAX_VALUE, cells.length, dist[i]);
        }
        boolean[] cellDone = new boolean[cells.length];
        boolean[] defenderDone = new boolean[nf];
        for (int k = 0; k < cells.length; k++) {
            int bestJ = -1;
            int bestI = -1;
            for (int j = 0; j < nf; j++) {
                if (defenderDone[j]) {
                    continue;
                }
                for (int i = 0; i < cells.length; i++) {
                    // defenders in index order, so on equal distance the lower defender wins, then the lower cell
                    if (!cellDone[i] && (bestJ < 0 || dist[i][j] < dist[bestI][bestJ]
                            || (dist[i][j] == dist[bestI][bestJ] && j == bestJ && cells[i] < cells[bestI]))) {
                        bestJ = j;
                        bestI = i;
                    }
                }
            }
            cellDone[bestI] = true;
            defenderDone[bestJ] = true;
            int d = freeDefenders[bestJ];
            goals[d] = cells[bestI];
            notes.add("  defender " + d + " at " + map.format(view.defenderStart(d)) + " -> " + map.format(cells[bestI])
                    + " " + Goals.distanceNote(dist[bestI][bestJ]));
        }
        return cells.length;
    }

    /** Defenders still without a goal: random targets no defender holds, then cells near the targets. */
    static void leftovers(DefenderView view, int[] goals, SplittableRandom rng, List<String> notes) {
        GridMap map = view.map();
        int n = goals.length;
        int m = view.targetCount();
        boolean[] used = new boolean[map.cells()];
        for (int g : goals) {
            if (g >= 0) {
                used[g] = true;
            }
        }
        int left = 0;
        for (int g : goals) {
            if (g < 0) {
                left++;
            }
        }
        if (left == 0) {
            return;
        }
        int[] open = new int[m];
        int k = 0;
        for (int t = 0; t < m; t++) {
            if (!used[view.target(t)]) {
                open[k++] = view.target(t);
            }
        }
        notes.add(left + (left == 1 ? " defender is" : " defenders are") + " left over: random targets among the " + k
                + " that no defender holds");
        Goals.shuffle(open, k, rng);
        int i = 0;
        for (int d = 0; d < n && i < k; d++) {
            if (goals[d] < 0) {
                goals[d] = open[i++];
                used[goals[d]] = true;
                notes.add("  defender " + d + " at " + map.format(view.defenderStart(d)) + " -> random target "
                        + map.format(goals[d]));
            }
        }
        Goals.placeBeyondTargets(view, goals, used, notes);
    }
}
