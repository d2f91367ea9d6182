package org.areaprotection.strategy;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LayeredBfs;

/** Shared pieces of allocation: random draws and placing defenders beyond the number of targets. */
final class Goals {
    private Goals() {
    }

    /** {@code n} goals, none assigned yet (-1 each). */
    static int[] unassigned(int n) {
        int[] goals = new int[n];
        Arrays.fill(goals, -1);
        return goals;
    }

    /** A mask of the map's cells, true on the view's targets: the cells no defender beyond them may take. */
    static boolean[] targetMask(DefenderView view) {
        boolean[] mask = new boolean[view.map().cells()];
        for (int t = 0; t < view.targetCount(); t++) {
            mask[view.target(t)] = true;
        }
        return mask;
    }

    /** {@code 0..n-1} in a uniformly random order drawn from {@code rng} (Fisher-Yates). */
    static int[] permutation(int n, SplittableRandom rng) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        shuffle(p, n, rng);
        return p;
    }

    /** Shuffles the first {@code n} entries of {@code a} in place. */
    static void shuffle(int[] a, int n, SplittableRandom rng) {
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
    }

    /**
     * The {@code count} passable cells nearest to the target set (multi-source BFS distance, ties to the
     * lower cell index) that are not already {@code used}; marks them used. Used for defenders beyond the
     * number of targets. Fewer are returned if the map has no more reachable cells. O(cells visited):
     * the search stops at the distance layer where it has found them ({@link Nearest}).
     */
    static int[] nearestFreeCells(GridMap map, int[] targets, boolean[] used, int count) {
        return new Nearest(map).freeCells(targets, used, count);
    }

    /**
     * {@link #nearestFreeCells} with its per-cell buffers allocated once, for callers that ask often. A
     * multi-source {@link LayeredBfs} from the targets, layer by layer, each layer's free cells taken in
     * index order, that stops at the layer where {@code count} cells are found: O(cells visited + their sort).
     */
    static final class Nearest {
        private final LayeredBfs bfs;
        private final int[] layer;

        Nearest(GridMap map) {
            bfs = new LayeredBfs(map);
            layer = new int[map.cells()];
        }

        /** See {@link Goals#nearestFreeCells}. */
        int[] freeCells(int[] targets, boolean[] used, int count) {
            int[] out = new int[Math.max(0, count)];
            int n = 0;
            if (out.length > 0) {
                bfs.start(targets);
                do {
                    int m = 0;
                    for (int i = 0; i < bfs.layerSize(); i++) {
                        int c = bfs.layerCell(i);
                        if (!used[c]) {
                            layer[m++] = c;
                        }
                    }
                    Arrays.sort(layer, 0, m); // ties in distance: the lower index first
                    for (int i = 0; i < m && n < out.length; i++) {
                        out[n++] = layer[i];
                    }
                } while (n < out.length && bfs.nextLayer());
            }
            for (int i = 0; i < n; i++) {
                used[out[i]] = true;
            }
            return n == out.length ? out : Arrays.copyOf(out, n);
        }
    }

    /**
     * Gives every defender whose goal is still -1 a free cell near the targets (in defender index order),
     * marking cells in {@code used}, and adds one explanation line per defender. On a map too small for
     * that, a defender keeps its own start if free, else takes the first unused passable cell, so the
     * goals stay injective whenever the map has enough passable cells.
     */
    static void placeBeyondTargets(DefenderView view, int[] goals, boolean[] used, List<String> notes) {
        GridMap map = view.map();
        int missing = 0;
        for (int g : goals) {
            if (g < 0) {
                missing++;
            }
        }
        if (missing == 0) {
            return;
        }
        int[] extra = nearestFreeCells(map, view.targets(), used, missing);
        int next = 0;
        int scan = 0;
        for (int d = 0; d < goals.length; d++) {
            if (goals[d] >= 0) {
                continue;
            }
            int g;
            String how;
            if (next < extra.length) {
                g = extra[next++];
                how = "a free cell near the targets";
            } else if (!used[view.defenderStart(d)]) {
                g = view.defenderStart(d);
                how = "its own start (no free cell near the targets left)";
            } else {
                while (scan < map.cells() && (used[scan] || !map.isPassable(scan))) {
                    scan++;
                }
                if (scan == map.cells()) {
                    throw new IllegalArgumentException("the map has fewer passable cells than there are defenders");
                }
                g = scan;
                how = "the first unused passable cell";
            }
            used[g] = true;
            goals[d] = g;
            notes.add("defender " + d + " at " + map.format(view.defenderStart(d)) + " -> " + map.format(g)
                    + ": " + how + " (more defenders than targets)");
        }
    }

    /** "(distance 5)" or "(unreachable)". */
    static String distanceNote(int dist) {
        return dist == DistanceFields.UNREACHABLE ? "(unreachable)" : "(distance " + dist + ")";
    }
}
