package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;

/**
 * Shortest paths on the static map that avoid a forbidden set F: the bottleneck strategy's estimate of
 * where each attacker walks (the paper's findShortestPaths).
 *
 * <p>A bidirectional breadth-first search that stops when the two sides meet, so it explores about half
 * the cells a one-sided search would. Neighbours are taken in the fixed order of
 * {@link GridMap#neighbours} (up, left, right, down), a cell keeps the parent that reached it first and
 * the sides alternate by a fixed rule, so a path is a deterministic function of (map, F, start, goal). It reads no cached distance field: an allocation costs no per-target field of
 * the size of the map, and its paths do not depend on what another run happened to cache. Every
 * per-cell record is a primitive array sized once; a search-id stamp tells current records from stale
 * ones. When a search fails, the components of the map without F are labelled (once until F changes), so
 * the many searches that fail after a door is closed cost O(1) each.
 *
 * <p>The start is never blocked (an attacker may stand on a forbidden cell); a forbidden goal has no path.
 * Not thread-safe; one estimator per allocation.
 */
final class PathEstimator {
    private final GridMap map;
    private final boolean[] forbidden;
    private int version;
    private final int[] component;
    private int labelledVersion = -1;
    private final int[] queue;
    private final int[] queueF;
    private final int[] queueB;
    private final int[] parentF;
    private final int[] parentB;
    private final int[] seenF;
    private final int[] seenB;
    private final int[] nbr = new int[4];
    private int meetU;
    private int meetV;
    private int searchId;

    PathEstimator(GridMap map) {
        this.map = map;
        int cells = map.cells();
        forbidden = new boolean[cells];
        component = new int[cells];
        queue = new int[cells];
        queueF = new int[cells];
        queueB = new int[cells];
        parentF = new int[cells];
        parentB = new int[cells];
        seenF = new int[cells];
        seenB = new int[cells];
    }

    boolean isForbidden(int cell) {
        return forbidden[cell];
    }

    /** Adds (or with {@code on == false} removes) cells to F. */
    void setForbidden(int[] cells, boolean on) {
        for (int c : cells) {
            forbidden[c] = on;
        }
        version++;
    }


    /**
     * A shortest path from {@code start} to {@code goal} avoiding F, as its cells from start to goal
     * inclusive (a fresh array), or {@code null} when F or the map cut them apart.
     */
    int[] path(int start, int goal) {
        if (start == goal) {
            return new int[] {start};
        }
        if (forbidden[goal] || !map.isPassable(goal) || !map.isPassable(start)) {
            return null;
        }
        if (labelledVersion == version && !forbidden[start] && component[start] != component[goal]) {
            return null;
        }
        if (!search(start, goal)) {
            if (labelledVersion != version) {
                label();
            }
            return null;
        }
        // meetU was reached from the start side, meetV from the goal side, and they are adjacent
        int len = 1;
        for (int c = meetU; c != start; c = parentF[c]) {
            len++;
        }
        for (int c = meetV; c != goal; c = parentB[c]) {
            len++;
        }
        int[] out = new int[len + 1];
        int i = 0;
        for (int c = meetU; c != start; c = parentF[c]) {
            i++;
        }
        int j = i;
        for (int c = meetU; ; c = parentF[c]) {
            out[j--] = c;
            if (c == start) {
                break;
            }
        }
        j = i + 1;
        for (int c = meetV; ; c = parentB[c]) {
            out[j++] = c;
            if (c == goal) {
                break;
            }
        }
        return out;
    }

    /**
     * Bidirectional BFS: whole layers, the side with the smaller frontier first (the start side on a
     * tie). The first edge found between a cell seen from one side and a cell seen from the other closes
     * a shortest path: with layers a and b complete and no meeting yet, every path is longer than a + b,
     * and the new edge gives exactly a + b + 1. Sets meetU (start side) and meetV (goal side).
     */
    private boolean search(int start, int goal) {
        int id = nextId();
        int fHead = 0;
        int fTail = 0;
        int bHead = 0;
        int bTail = 0;
        seenF[start] = id;
        queueF[fTail++] = start;
        seenB[goal] = id;
        queueB[bTail++] = goal;
        while (fHead < fTail && bHead < bTail) {
            boolean forward = fTail - fHead <= bTail - bHead;
            if (forward) {
                int end = fTail;
                for (; fHead < end; fHead++) {
                    int c = queueF[fHead];
                    int k = map.neighbours(c, nbr);
                    for (int i = 0; i < k; i++) {
                        int v = nbr[i];
                        if (forbidden[v]) {
                            continue;
                        }
                        if (seenB[v] == id) {
                            meetU = c;
                            meetV = v;
                            return true;
                        }
                        if (seenF[v] != id) {
                            seenF[v] = id;
                            parentF[v] = c;
                            queueF[fTail++] = v;
                        }
                    }
                }
            } else {
                int end = bTail;
                for (; bHead < end; bHead++) {
                    int c = queueB[bHead];
                    int k = map.neighbours(c, nbr);
                    for (int i = 0; i < k; i++) {
                        int v = nbr[i];
                        if (forbidden[v]) {
                            continue;
                        }
                        if (seenF[v] == id) {
                            meetU = v;
                            meetV = c;
                            return true;
                        }
                        if (seenB[v] != id) {
                            seenB[v] = id;
                            parentB[v] = c;
                            queueB[bTail++] = v;
                        }
                    }
                }
            }
        }
        return false;
    }

    /** Labels the components of (passable minus F), 4-connected. */
    private void label() {
        Components.label(map, c -> forbidden[c], component, null, queue);
        labelledVersion = version;
    }

    private int nextId() {
        if (++searchId == Integer.MAX_VALUE) {
            Arrays.fill(seenF, 0);
            Arrays.fill(seenB, 0);
            searchId = 1;
        }
        return searchId;
    }
}
