package org.areaprotection.grid;

import java.util.Arrays;

/**
 * Connected components of a map's open cells, 4-connected as every search here moves: one labelling
 * kernel for the path estimator (passable minus a forbidden set), the lazy distances (passable cells),
 * the attackers' grid and map windows. (The mover labels on demand with a loop of its own that reads its
 * per-cell codes, in {@code move.BlockedComponents}, to save a call per cell.) Labels are numbered from 0 in the order of
 * each component's lowest cell; O(cells), nothing allocated: the caller owns the arrays.
 */
public final class Components {
    /** Cells to treat as walls besides the map's obstacles. */
    @FunctionalInterface
    public interface Closed {
        boolean closed(int cell);
    }

    private Components() {
    }

    /**
     * Labels the components of the passable cells that are not {@code closed} (null: none closed).
     *
     * @param component receives per cell its component's label, or -1 for a blocked or closed cell
     * @param size      receives per label the component's number of cells (null: not wanted)
     * @param queue     scratch of at least {@code cells} entries
     * @return the number of components
     * @throws IllegalArgumentException if an array is shorter than the map
     */
    public static int label(GridMap map, Closed closed, int[] component, int[] size, int[] queue) {
        int cells = map.cells();
        if (component.length < cells || queue.length < cells || (size != null && size.length < cells)) {
            throw new IllegalArgumentException("arrays shorter than the map's " + cells + " cells");
        }
        Arrays.fill(component, 0, cells, -1);
        int next = 0;
        for (int s = 0; s < cells; s++) {
            if (component[s] >= 0 || !open(map, closed, s)) {
                continue;
            }
            int id = next++;
            int n = labelFrom(map, closed, s, id, 0, component, queue);
            if (size != null) {
                size[id] = n;
            }
        }
        return next;
    }

    /**
     * Labels one component: the open cells (passable, not {@code closed}) connected to {@code seed} get
     * {@code id}. A cell counts as labelled already when its entry is at least {@code labelledFrom}, so
     * a caller labelling on demand can keep entries of earlier labellings (all below {@code labelledFrom})
     * instead of clearing the array; entries in the component must be below it. O(the component's cells
     * and their neighbours); nothing allocated.
     *
     * @param seed  an open cell (not checked)
     * @param queue scratch of at least the component's size
     * @return the component's number of cells
     */
    static int labelFrom(GridMap map, Closed closed, int seed, int id, int labelledFrom, int[] component, int[] queue) {
        int cells = map.cells();
        int w = map.width();
        int head = 0;
        int tail = 0;
        component[seed] = id;
        queue[tail++] = seed;
        while (head < tail) {
            int c = queue[head++];
            int x = c % w;
            if (c >= w) {
                tail = visit(map, closed, component, queue, c - w, id, labelledFrom, tail);
            }
            if (x > 0) {
                tail = visit(map, closed, component, queue, c - 1, id, labelledFrom, tail);
            }
            if (x < w - 1) {
                tail = visit(map, closed, component, queue, c + 1, id, labelledFrom, tail);
            }
            if (c + w < cells) {
                tail = visit(map, closed, component, queue, c + w, id, labelledFrom, tail);
            }
        }
        return tail;
    }

    /** Whether {@code c} is passable and not {@code closed} (null: none closed). */
    static boolean open(GridMap map, Closed closed, int c) {
        return map.isPassable(c) && (closed == null || !closed.closed(c));
    }

    private static int visit(GridMap map, Closed closed, int[] component, int[] queue, int c, int id, int labelledFrom,
            int tail) {
        if (component[c] < labelledFrom && open(map, closed, c)) {
            component[c] = id;
            queue[tail++] = c;
        }
        return tail;
    }
}
