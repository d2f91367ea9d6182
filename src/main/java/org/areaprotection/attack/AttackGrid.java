package org.areaprotection.attack;

import org.areaprotection.grid.GridMap;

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
    private int guardStamp = 1;
    private final long[] cost;
    private final int[] viaGuard;     // cell -> length of the shortest way to the target that passes a guarded cell
    private final int[] pairQueue;    // (cell, passed) states of that search
    private final int[] nb = new int[4];
    // binary heap of (key << 24 | cell) would limit maps; keep keys and cells side by side
    private long[] heapKey;
    private int[] heapCell;

    AttackGrid(GridMap map) {
        this.map = map;
        int n = map.cells();
        dist = new int[n];
        queue = new int[n];
        blocked = new int[n];
        guarded = new int[n];
        cost = new long[n];
        viaGuard = new int[n];
        pairQueue = new int[2 * n];
        heapKey = new long[64];
        heapCell = new int[64];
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
        int size = 0;
        for (int i = 0; i < count; i++) {
            cost[targets[i]] = 0;
            size = push(size, 0, targets[i]);
        }
        while (size > 0) {
            long key = heapKey[0];
            int c = heapCell[0];
            size = pop(size);
            if (key != cost[c]) {
                continue; // a stale entry
            }
            long through = key + weight(c);
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (through < cost[n]) {
                    cost[n] = through;
                    size = push(size, through, n);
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

    private int push(int size, long key, int cell) {
        if (size == heapKey.length) {
            heapKey = java.util.Arrays.copyOf(heapKey, size * 2);
            heapCell = java.util.Arrays.copyOf(heapCell, size * 2);
        }
        int i = size++;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (heapKey[parent] <= key) {
                break;
            }
            heapKey[i] = heapKey[parent];
            heapCell[i] = heapCell[parent];
            i = parent;
        }
        heapKey[i] = key;
        heapCell[i] = cell;
        return size;
    }

    private int pop(int size) {
        size--;
        long key = heapKey[size];
        int cell = heapCell[size];
        int i = 0;
        while (true) {
            int child = 2 * i + 1;
            if (child >= size) {
                break;
            }
            if (child + 1 < size && heapKey[child + 1] < heapKey[child]) {
                child++;
            }
            if (heapKey[child] >= key) {
                break;
            }
            heapKey[i] = heapKey[child];
            heapCell[i] = heapCell[child];
            i = child;
        }
        if (size > 0) {
            heapKey[i] = key;
            heapCell[i] = cell;
        }
        return size;
    }
}
