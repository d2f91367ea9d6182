package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * The free targets nearest a cell, for greedy's "each defender takes the nearest free target" without a
 * search of the whole ball around the defender: A* towards the target set, guided by the distance to the
 * nearest target of all (free or taken), which one multi-source BFS per allocation gives.
 *
 * <p>That distance h (to the nearest of any set of targets that holds every free one) is consistent (it changes by at most one per move) and never above the distance to
 * the nearest free target, so A* that takes cells in order of f = g + h expands every cell of f below the
 * nearest free target's distance D, and before it takes a cell of f above D, every free target at
 * distance D (each lies at f = D: h is 0 on targets). {@link #nearest} empties the bucket f = D and stops:
 * the answer is the lowest of the free targets it expanded there, exactly as the layer-by-layer BFS's
 * "nearest layer with a free target, its lowest cell", but over the cells on near-shortest paths towards
 * the targets instead of every cell within D. Since f grows by 0, 1 or 2 per move, the open list is three
 * stacks (f, f + 1, f + 2); within one f the order is the stacks', which changes no answer.
 *
 * <p>A search that empties every bucket without a free target has expanded its start's whole component,
 * which it then lists ({@link #reachedCell}) so that {@link FreeTargets#markDry} can skip later searches
 * there. A start whose component holds no target at all costs nothing.
 *
 * <p>Memory: three int arrays of the map's size (the heuristic, the best g, the BFS's queue) and a bit set, allocated once; the stacks grow to the cells
 * of the largest search. Idle between allocations (every cell's best g unknown, no cell expanded), so one
 * object may be kept in the map's scratch pool; not thread-safe.
 */
final class NearestTargets {
    private static final int UNKNOWN = Integer.MAX_VALUE;
    private final GridMap map;
    private final int[] h; // distance to the nearest target of the current allocation's list, UNREACHABLE if none
    private final int[] bestG; // best start distance found by the current search, UNKNOWN outside it
    private final long[] expanded; // bit per cell: expanded by the current search
    private final int[] queue; // the heuristic's BFS
    private int[] touched = new int[64]; // cells whose bestG the current search set, to reset afterwards
    private int touchedCount;
    private final int[][] stacks = {new int[64], new int[64], new int[64]}; // f, f + 1, f + 2 (rotating)
    private final int[] sizes = new int[3];
    private int distance;
    private boolean exhausted;

    NearestTargets(GridMap map) {
        this.map = map;
        this.h = new int[map.cells()];
        this.bestG = new int[map.cells()];
        Arrays.fill(bestG, UNKNOWN);
        this.expanded = new long[(map.cells() + 63) >>> 6];
        this.queue = new int[map.cells()];
    }

    /** The map searched. */
    GridMap map() {
        return map;
    }

    /**
     * Sets the heuristic of the searches that follow: one multi-source BFS from {@code targets}, which must
     * include every target still free when they search (the allocation's targets, or those still free).
     * O(cells).
     */
    void aim(int[] targets) {
        DistanceFields.bfs(map, targets, h, queue);
    }

    /**
     * Aims again, at the targets still free ({@link #aim}), when the last search reached more than a fifth
     * of the map's cells: the heuristic, the distance to the nearest target of a set that only loses
     * members, grows looser with every target taken (a search then reaches every cell of f up to the
     * nearest free one's distance, a slack of about the target area's width), and one BFS of the map is
     * cheaper than such searches. Whether it aims changes no answer, only what the searches cost. O(cells)
     * when it aims, else O(1).
     */
    void reaimIfWide(FreeTargets free) {
        if (touchedCount > map.cells() / 5) {
            aim(free.freeCells());
        }
    }

    /**
     * The lowest cell among the free targets nearest {@code start} (passable), or -1 when no free target
     * is reachable; {@link #distance()} is then its distance. A search that returns -1 after expanding the
     * component lists it ({@link #reachedCell}) until the next search. O(cells with f at most D).
     */
    int nearest(int start, FreeTargets free) {
        reset();
        exhausted = false;
        if (h[start] == DistanceFields.UNREACHABLE) {
            return -1; // no target at all in the component
        }
        int w = map.width();
        int cells = map.cells();
        int f = h[start];
        int base = 0; // stacks[base] holds f, stacks[(base + 1) % 3] f + 1, stacks[(base + 2) % 3] f + 2
        Arrays.fill(sizes, 0);
        touch(start, 0);
        push(0, start);
        int best = -1;
        while (true) {
            while (sizes[base] > 0) {
                int c = stacks[base][--sizes[base]];
                long bit = 1L << c;
                if ((expanded[c >>> 6] & bit) != 0) {
                    continue; // taken before with a smaller f
                }
                expanded[c >>> 6] |= bit;
                if (free.freeAt(c) && (best < 0 || c < best)) {
                    best = c;
                }
                int ng = bestG[c] + 1;
                int x = c % w;
                if (c >= w) {
                    relax(c - w, ng, f, base);
                }
                if (x > 0) {
                    relax(c - 1, ng, f, base);
                }
                if (x < w - 1) {
                    relax(c + 1, ng, f, base);
                }
                if (c + w < cells) {
                    relax(c + w, ng, f, base);
                }
            }
            if (best >= 0) {
                distance = f;
                break;
            }
            if (sizes[(base + 1) % 3] == 0 && sizes[(base + 2) % 3] == 0) {
                exhausted = true;
                break;
            }
            base = (base + 1) % 3;
            f++;
        }
        return best;
    }

    private void relax(int v, int ng, int f, int base) {
        if (!map.isPassable(v) || (expanded[v >>> 6] & (1L << v)) != 0 || bestG[v] <= ng) {
            return;
        }
        if (bestG[v] == UNKNOWN) {
            touch(v, ng);
        } else {
            bestG[v] = ng;
        }
        int fv = ng + h[v]; // f, f + 1 or f + 2: h changes by at most one per move
        push((base + fv - f) % 3, v);
    }

    private void touch(int c, int g) {
        if (touchedCount == touched.length) {
            touched = Arrays.copyOf(touched, 2 * touchedCount);
        }
        touched[touchedCount++] = c;
        bestG[c] = g;
    }

    private void push(int k, int c) {
        if (sizes[k] == stacks[k].length) {
            stacks[k] = Arrays.copyOf(stacks[k], 2 * sizes[k]);
        }
        stacks[k][sizes[k]++] = c;
    }

    /** The distance of the last {@link #nearest} answer. */
    int distance() {
        return distance;
    }

    /** Whether the last search expanded its start's component without meeting a free target. */
    boolean exhausted() {
        return exhausted;
    }

    /** Number of cells the last search reached (all of its component when it was {@link #exhausted}). */
    int reachedCount() {
        return touchedCount;
    }

    /** The i-th cell the last search reached. */
    int reachedCell(int i) {
        return touched[i];
    }

    /** Back to idle after the last search (each search also begins with it): O(cells it reached). */
    void reset() {
        for (int i = 0; i < touchedCount; i++) {
            int c = touched[i];
            bestG[c] = UNKNOWN;
            expanded[c >>> 6] = 0;
        }
        touchedCount = 0;
    }
}
