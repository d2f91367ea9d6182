package org.areaprotection.attack;

import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LongIntHeap;

/**
 * The per-cell work of the attacker strategies over one map, with buffers allocated once per run: a BFS
 * that treats marked cells as walls (the defenders' current cells, arrived attackers), and a search for
 * the least-guarded way to a cell (Dijkstra on {@code 1 + cells x guarded}, so the number of guarded cells
 * on the way comes first and its length second). Marks are stamps, so clearing is O(1). Not thread-safe.
 */
final class AttackGrid {
    static final int UNREACHABLE = Integer.MAX_VALUE;
    private final GridMap map;
    private final int[] dist;
    private final int[] queue;
    private final int[] blocked;
    private int blockStamp = 1;
    private final int[] guarded;
    private int seekStamp = 1;
    // the bordered copy for the bounded BFS: (width + 2) x (height + 2), row stride width + 2
    private final int stride;
    private final byte[] open;
    private final int[] seen;
    private final int[] padDist;
    private final int[] padQueue;
    private final int[] padSought;
    private int bfsStamp;
    private int guardStamp = 1;
    private final long[] cost;
    private final int[] viaGuard;     // cell -> length of the shortest way to the target that passes a guarded cell
    private final int[] pairQueue;    // (cell, passed) states of that search
    private final int[] nb = new int[4];
    private final LongIntHeap heap = new LongIntHeap(64); // (cost, cell), the weighted search's open list

    AttackGrid(GridMap map) {
        this.map = map;
        int n = map.cells();
        dist = new int[n];
        queue = new int[n];
        blocked = new int[n];
        guarded = new int[n];
        stride = map.width() + 2;
        int padded = stride * (map.height() + 2);
        open = new byte[padded];
        seen = new int[padded];
        padDist = new int[padded];
        padQueue = new int[padded];
        padSought = new int[padded];
        cost = new long[n];
        viaGuard = new int[n];
        pairQueue = new int[2 * n];
    }

    GridMap map() {
        return map;
    }

    /** Forgets every wall. */
    void clearWalls() {
        blockStamp++;
    }

    void wall(int cell) {
        blocked[cell] = blockStamp;
    }

    boolean isWall(int cell) {
        return blocked[cell] == blockStamp;
    }

    /** Forgets the cells a bounded BFS looks for. */
    void clearSought() {
        seekStamp++;
    }

    /** A cell {@link #boundedDistancesFrom} looks for (each cell counted once). */
    void seek(int cell) {
        padSought[pad(cell)] = seekStamp;
    }

    /**
     * Distances from {@code source} around the walls, stopping once the {@code count} sought cells
     * ({@link #seek}) are reached; read them with {@link #reached}, valid until the next call. Runs on a
     * copy of the map with a border of walls ({@link #prepareWalls}), so the inner loop is four offsets
     * and one array read per neighbour: the re-matching of 100 attackers runs 100 of these.
     */
    void boundedDistancesFrom(int source, int count) {
        bfsStamp++;
        int s = pad(source);
        if (open[s] == 0) {
            return;
        }
        int[] step = {1, -1, stride, -stride};
        int head = 0;
        int tail = 0;
        seen[s] = bfsStamp;
        padDist[s] = 0;
        padQueue[tail++] = s;
        int found = padSought[s] == seekStamp ? 1 : 0;
        while (head < tail && found < count) {
            int c = padQueue[head++];
            int d = padDist[c] + 1;
            for (int i = 0; i < 4; i++) {
                int n = c + step[i];
                if (open[n] != 0 && seen[n] != bfsStamp) {
                    seen[n] = bfsStamp;
                    padDist[n] = d;
                    padQueue[tail++] = n;
                    if (padSought[n] == seekStamp) {
                        found++;
                    }
                }
            }
        }
    }

    /** The distance the last {@link #boundedDistancesFrom} found to {@code cell}, or {@link #UNREACHABLE}. */
    int reached(int cell) {
        int p = pad(cell);
        return seen[p] == bfsStamp ? padDist[p] : UNREACHABLE;
    }

    /**
     * Copies the whole last search (it must have been run with a count it could not reach, so it covered
     * the source's component) into {@code field}, {@link #UNREACHABLE} elsewhere; read it with
     * {@link #at}. For callers that keep a field per source while the walls stay.
     */
    void keepLast(int[] field) {
        for (int p = 0; p < field.length; p++) {
            field[p] = seen[p] == bfsStamp ? padDist[p] : UNREACHABLE;
        }
    }

    /** Cells of the bordered grid: the length of a field for {@link #keepLast}. */
    int paddedCells() {
        return open.length;
    }

    /** A kept field's distance to {@code cell}. */
    int at(int[] field, int cell) {
        return field[pad(cell)];
    }

    /** Copies passability minus the walls into the bordered grid; call after the walls are set. O(cells). */
    void prepareWalls() {
        int w = map.width();
        for (int y = 0; y < map.height(); y++) {
            for (int x = 0; x < w; x++) {
                int c = y * w + x;
                open[pad(c)] = (byte) (map.isPassable(c) && !isWall(c) ? 1 : 0);
            }
        }
    }

    private int pad(int cell) {
        int w = map.width();
        return (cell / w + 1) * stride + cell % w + 1;
    }

    /**
     * Distances from {@code source} to every cell around the walls, into the returned buffer (valid until
     * the next call; {@link #UNREACHABLE} where cut off, everywhere when the source is a wall). O(cells).
     */
    int[] distancesFrom(int source) {
        java.util.Arrays.fill(dist, UNREACHABLE);
        if (isWall(source) || !map.isPassable(source)) {
            return dist;
        }
        int head = 0;
        int tail = 0;
        dist[source] = 0;
        queue[tail++] = source;
        while (head < tail) {
            int c = queue[head++];
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (dist[n] == UNREACHABLE && !isWall(n)) {
                    dist[n] = dist[c] + 1;
                    queue[tail++] = n;
                }
            }
        }
        return dist;
    }

    /** Marks the cells within one step of each given cell (the cells themselves included) as guarded. */
    void guardAround(AttackerView view) {
        guardStamp++;
        for (int d = 0; d < view.defenders(); d++) {
            int c = view.defenderCell(d);
            guarded[c] = guardStamp;
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                guarded[nb[i]] = guardStamp;
            }
        }
    }

    boolean isGuarded(int cell) {
        return guarded[cell] == guardStamp;
    }

    /** The weight of entering a cell on a way in: 1, plus the map's cell count when guarded. */
    long weight(int cell) {
        return 1 + (isGuarded(cell) ? (long) map.cells() : 0);
    }

    /** Guarded cells a way of cost {@code c} (from {@link #waysTo}) passes. */
    long guardsOf(long c) {
        return c / map.cells();
    }

    /**
     * The least cost of a way from every cell to {@code target}, counting the weights of the cells
     * entered (target included, the start not), into the returned buffer (valid until the next call;
     * {@code Long.MAX_VALUE} where none). O(cells log cells).
     */
    long[] waysTo(int target) {
        return waysTo(new int[] {target}, 1);
    }

    /** As {@link #waysTo(int)}, to the nearest of {@code targets[0..count)} (a multi-source search). */
    long[] waysTo(int[] targets, int count) {
        java.util.Arrays.fill(cost, Long.MAX_VALUE);
        heap.clear();
        for (int i = 0; i < count; i++) {
            cost[targets[i]] = 0;
            heap.push(0, targets[i]);
        }
        while (heap.size() > 0) {
            long key = heap.minKey();
            int c = heap.pop();
            if (key != cost[c]) {
                continue; // a stale entry
            }
            long through = key + weight(c);
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (through < cost[n]) {
                    cost[n] = through;
                    heap.push(through, n);
                }
            }
        }
        return cost;
    }

    /**
     * For every cell, the length of the shortest way to {@code target} (static map) that passes at least
     * one guarded cell, the cell itself or the target included, into the returned buffer (valid until
     * the next call; {@link #UNREACHABLE} where none). A BFS over (cell, passed a guarded cell) pairs
     * from the target backwards, O(cells); uses the distance buffer as its second layer.
     */
    int[] guardedWaysTo(int target) {
        java.util.Arrays.fill(viaGuard, UNREACHABLE);
        java.util.Arrays.fill(dist, UNREACHABLE); // the layer of ways not yet past a guarded cell
        int head = 0;
        int tail = 0;
        if (isGuarded(target)) {
            viaGuard[target] = 0;
            pairQueue[tail++] = target << 1 | 1;
        } else {
            dist[target] = 0;
            pairQueue[tail++] = target << 1;
        }
        while (head < tail) {
            int state = pairQueue[head++];
            int c = state >>> 1;
            boolean passed = (state & 1) == 1;
            int d = passed ? viaGuard[c] : dist[c];
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (passed || isGuarded(n)) {
                    if (viaGuard[n] == UNREACHABLE) {
                        viaGuard[n] = d + 1;
                        pairQueue[tail++] = n << 1 | 1;
                    }
                } else if (dist[n] == UNREACHABLE) {
                    dist[n] = d + 1;
                    pairQueue[tail++] = n << 1;
                }
            }
        }
        return viaGuard;
    }

    /** The next cell from {@code c} on a least-cost way to the target of the last {@link #waysTo}. */
    int nextOnWay(int c) {
        int k = map.neighbours(c, nb);
        int best = -1;
        for (int i = 0; i < k; i++) {
            int n = nb[i];
            if (cost[n] != Long.MAX_VALUE && cost[n] + weight(n) == cost[c] && (best < 0 || n < best)) {
                best = n;
            }
        }
        return best;
    }
}
