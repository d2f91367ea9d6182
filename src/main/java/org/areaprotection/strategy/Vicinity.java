package org.areaprotection.strategy;

import org.areaprotection.grid.GridMap;

/**
 * The bottleneck strategy's search of the vicinity of a busy vertex w (docs/model.md §5 step 4, the paper's
 * searchVicinity): an expanding square of Chebyshev radius r = 1..R around w. The blocked cells seen so
 * far (static obstacles, cells the caller marks as blocked, and, when {@code borderBlocked}, cells off
 * the map) are grouped into 8-connected components with a union-find as each ring is added. At the first
 * r where there are two or more components, the bottleneck is the set of free cells on a shortest
 * 8-connected path of free cells inside the square from one component to another: filled with
 * defenders, it joins the two obstacles into one 8-connected wall, which no 4-connected walk crosses.
 *
 * <p>Among paths with the fewest cells the search prefers the one with the fewest diagonal links,
 * counting the links to the two obstacles at its ends (so a door is closed in its own row rather than
 * in front of it, diagonally), then the one crossed by the most estimated paths (the sum of
 * {@code m - f(c)} is smallest), then a fixed order: components in the order of their first cell in
 * the square (row-major), BFS in the neighbour order of {@link #DX}/{@link #DY}. A pure function of its
 * inputs.
 *
 * <p>Cost: O(R^2) per call for the rings and the union-find, plus one BFS over the square per component
 * at the radius where the bottleneck appears, pruned by the best path so far. All scratch is allocated
 * once, sized (2R+1)^2.
 */
final class Vicinity {
    /** A bottleneck: its cells in path order, the radius where it appeared, the components seen then. */
    record Found(int[] cells, int radius, int components) {
    }

    // 8 neighbours; the first four are the orthogonal ones
    static final int[] DX = {0, -1, 1, 0, -1, 1, -1, 1};
    static final int[] DY = {-1, 0, 0, 1, -1, -1, 1, 1};
    private static final int DIAG_SHIFT = 40;

    private final GridMap map;
    private final int radius;
    private final boolean borderBlocked;
    private final int side;
    private final int[] present;   // == stamp: the local cell is in the current square
    private final boolean[] blocked;
    private final int[] uf;
    private final int[] cellOf;    // local -> global cell, -1 off the map
    private int stamp;
    private int components;

    // BFS scratch
    private final int[] visit;     // == bfsStamp: reached in this BFS
    private final int[] layer;
    private final long[] sec;
    private final int[] parent;
    private final int[] queue;
    private final int[] roots;
    private int bfsStamp;

    Vicinity(GridMap map, int radius, boolean borderBlocked) {
        if (radius < 1) {
            throw new IllegalArgumentException("radius must be at least 1, got " + radius);
        }
        this.map = map;
        this.radius = radius;
        this.borderBlocked = borderBlocked;
        this.side = 2 * radius + 1;
        int n = side * side;
        present = new int[n];
        blocked = new boolean[n];
        uf = new int[n];
        cellOf = new int[n];
        visit = new int[n];
        layer = new int[n];
        sec = new long[n];
        parent = new int[n];
        queue = new int[n];
        roots = new int[n];
    }

    /**
     * Searches around {@code w}.
     *
     * @param extraBlocked cells to count as blocked besides the static obstacles (cells already given to
     *                     defenders, rejected bottlenecks)
     * @param f            estimated paths per cell, for the tie-break; {@code m} the number of attackers
     * @return the bottleneck, or {@code null} when no radius up to R shows two components
     */
    Found search(int w, boolean[] extraBlocked, int[] f, int m) {
        stamp++;
        components = 0;
        int wx = map.x(w);
        int wy = map.y(w);
        add(0, 0, wx, wy, extraBlocked, 0);
        for (int r = 1; r <= radius; r++) {
            for (int dy = -r; dy <= r; dy++) {
                if (dy == -r || dy == r) {
                    for (int dx = -r; dx <= r; dx++) {
                        add(dx, dy, wx, wy, extraBlocked, r);
                    }
                } else {
                    add(-r, dy, wx, wy, extraBlocked, r);
                    add(r, dy, wx, wy, extraBlocked, r);
                }
            }
            if (components >= 2) {
                int[] cells = shortestGap(r, f, m);
                return new Found(cells, r, components);
            }
        }
        return null;
    }

    private int local(int dx, int dy) {
        return (dy + radius) * side + (dx + radius);
    }

    /** The local index of neighbour k (of the eight) of offset (dx, dy), or -1 when it lies outside radius r. */
    private int neighbour(int dx, int dy, int k, int r) {
        int nx = dx + DX[k];
        int ny = dy + DY[k];
        return Math.abs(nx) > r || Math.abs(ny) > r ? -1 : local(nx, ny);
    }

    private void add(int dx, int dy, int wx, int wy, boolean[] extraBlocked, int r) {
        int x = wx + dx;
        int y = wy + dy;
        boolean inside = map.inside(x, y);
        if (!inside && !borderBlocked) {
            return; // the prototype's behaviour: the square is clipped to the map
        }
        int li = local(dx, dy);
        present[li] = stamp;
        int c = inside ? map.cell(x, y) : -1;
        cellOf[li] = c;
        boolean b = !inside || !map.isPassable(c) || extraBlocked[c];
        blocked[li] = b;
        if (!b) {
            return;
        }
        uf[li] = li;
        components++;
        for (int k = 0; k < 8; k++) {
            int ni = neighbour(dx, dy, k, r);
            if (ni >= 0 && present[ni] == stamp && blocked[ni] && ni != li && union(li, ni)) {
                components--;
            }
        }
    }

    private int find(int i) {
        while (uf[i] != i) {
            uf[i] = uf[uf[i]];
            i = uf[i];
        }
        return i;
    }

    private boolean union(int a, int b) {
        int ra = find(a);
        int rb = find(b);
        if (ra == rb) {
            return false;
        }
        if (ra < rb) {
            uf[rb] = ra;
        } else {
            uf[ra] = rb;
        }
        return true;
    }

    /** The best free path between two components of the square of radius r, as global cells. */
    private int[] shortestGap(int r, int[] f, int m) {
        int nRoots = 0;
        for (int dy = -r; dy <= r; dy++) {
            for (int dx = -r; dx <= r; dx++) {
                int li = local(dx, dy);
                if (present[li] == stamp && blocked[li] && find(li) == li) {
                    roots[nRoots++] = li;
                }
            }
        }
        int bestCells = Integer.MAX_VALUE;
        long bestSec = Long.MAX_VALUE;
        int[] bestPath = null;
        for (int i = 0; i < nRoots; i++) {
            int a = roots[i];
            bfsStamp++;
            int head = 0;
            int tail = 0;
            // sources: free cells touching component a, in row-major order
            for (int dy = -r; dy <= r; dy++) {
                for (int dx = -r; dx <= r; dx++) {
                    int li = local(dx, dy);
                    if (present[li] != stamp || blocked[li]) {
                        continue;
                    }
                    int contact = contact(dx, dy, r, a, true);
                    if (contact >= 0) {
                        visit[li] = bfsStamp;
                        layer[li] = 1;
                        sec[li] = ((long) contact << DIAG_SHIFT) + weight(li, f, m);
                        parent[li] = -1;
                        queue[tail++] = li;
                    }
                }
            }
            int found = -1;
            long foundSec = Long.MAX_VALUE;
            int depth = 1;
            while (head < tail && depth <= bestCells) {
                int layerEnd = tail;
                for (int q = head; q < layerEnd; q++) {
                    int u = queue[q];
                    int ux = u % side - radius;
                    int uy = u / side - radius;
                    int end = contact(ux, uy, r, a, false);
                    if (end >= 0) {
                        long s = sec[u] + ((long) end << DIAG_SHIFT);
                        if (s < foundSec) {
                            foundSec = s;
                            found = u;
                        }
                    }
                }
                if (found >= 0) {
                    break;
                }
                for (int q = head; q < layerEnd; q++) {
                    int u = queue[q];
                    int ux = u % side - radius;
                    int uy = u / side - radius;
                    for (int k = 0; k < 8; k++) {
                        int v = neighbour(ux, uy, k, r);
                        if (v < 0 || present[v] != stamp || blocked[v]) {
                            continue;
                        }
                        long s = sec[u] + ((long) (k >= 4 ? 1 : 0) << DIAG_SHIFT) + weight(v, f, m);
                        if (visit[v] != bfsStamp) {
                            visit[v] = bfsStamp;
                            layer[v] = depth + 1;
                            sec[v] = s;
                            parent[v] = u;
                            queue[tail++] = v;
                        } else if (layer[v] == depth + 1 && s < sec[v]) {
                            sec[v] = s;
                            parent[v] = u;
                        }
                    }
                }
                head = layerEnd;
                depth++;
            }
            if (found >= 0 && (depth < bestCells || (depth == bestCells && foundSec < bestSec))) {
                bestCells = depth;
                bestSec = foundSec;
                int[] path = new int[depth];
                int j = depth - 1;
                for (int u = found; u >= 0; u = parent[u]) {
                    path[j--] = cellOf[u];
                }
                bestPath = path;
            }
        }
        // two components in a square always have a free path between them (see the class comment)
        return bestPath;
    }

    /**
     * How the free local cell (dx, dy) touches blocked cells: with {@code same} those of component
     * {@code root}, else those of any other component. 0 if orthogonally, 1 if only diagonally, -1 not at all.
     */
    private int contact(int dx, int dy, int r, int root, boolean same) {
        int best = -1;
        for (int k = 0; k < 8; k++) {
            int ni = neighbour(dx, dy, k, r);
            if (ni < 0 || present[ni] != stamp || !blocked[ni]) {
                continue;
            }
            if ((find(ni) == root) == same) {
                int c = k >= 4 ? 1 : 0;
                if (best < 0 || c < best) {
                    best = c;
                }
                if (best == 0) {
                    return 0;
                }
            }
        }
        return best;
    }

    private long weight(int li, int[] f, int m) {
        if (f == null) {
            return 0;
        }
        return Math.max(0, m - f[cellOf[li]]);
    }
}
