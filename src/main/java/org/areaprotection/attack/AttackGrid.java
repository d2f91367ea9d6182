package org.areaprotection.attack;

import org.areaprotection.grid.GridMap;

/**
 * The per-cell work of the attacker strategies over one map, with buffers allocated once per run: a
 * bordered copy of the map that treats marked cells as walls (the defenders' current cells, arrived
 * attackers) for {@link WaveDistances}, the components around those walls, a search for
 * the least-guarded way to a cell (Dijkstra on {@code 1 + cells x guarded}, so the number of guarded cells
 * on the way comes first and its length second), and whether a shortest way to a cell is guarded. Marks
 * are stamps, so clearing is O(1). Not thread-safe.
 */
final class AttackGrid {
    static final int UNREACHABLE = Integer.MAX_VALUE;
    private final GridMap map;
    private final int[] blocked;
    private int blockStamp = 1;
    private final int[] guarded;
    private final int[] component;   // cell -> its component around the walls, -1 on walls (labelComponents)
    private final int[] labelQueue;
    private final org.areaprotection.grid.Components.Closed walled = this::isWall;
    // the bordered copy for the re-matching's BFS (WaveDistances): (width + 2) x (height + 2), row stride
    // width + 2; all ones on the open cells, zero on walls, obstacles and the border
    private final int stride;
    private final long[] openMask;
    private int guardStamp = 1;
    private final long[] cost;
    private final int[] taint;        // cell -> taintStamp + 1: a shortest way from it is guarded; taintStamp: none is
    private int taintStamp = 2;
    private final int[] taintStack;
    private final int[] nb = new int[4];
    // (length << 32 | cell) entries of the least-guarded search: this level's arrivals, its queue, the next level's
    private long[] level = new long[64];
    private long[] queue = new long[64];
    private long[] nextLevel = new long[64];
    // where the least-cost search stands (startWaysTo, settleNext): cells settled carry settleStamp
    private final int[] settled;
    private int settleStamp;
    private long searchBase;
    private int searchFrom;
    private int searchHead;
    private int searchTail;
    private int searchAbove;
    private int searchSeeds;

    AttackGrid(GridMap map) {
        this.map = map;
        int n = map.cells();
        blocked = new int[n];
        guarded = new int[n];
        component = new int[n];
        labelQueue = new int[n];
        stride = map.width() + 2;
        int padded = stride * (map.height() + 2);
        openMask = new long[padded];
        cost = new long[n];
        taint = new int[n];
        taintStack = new int[n];
        settled = new int[n];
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

    /** Labels the components of the open cells around the walls; read them with {@link #component}. O(cells). */
    void labelComponents() {
        org.areaprotection.grid.Components.label(map, walled, component, null, labelQueue);
    }

    /** The component of {@code cell} at the last {@link #labelComponents}, or -1 for a wall or an obstacle. */
    int component(int cell) {
        return component[cell];
    }

    /** Cells of the bordered grid. */
    int paddedCells() {
        return openMask.length;
    }

    /** The bordered grid's row stride: width + 2. */
    int stride() {
        return stride;
    }

    /** Per cell of the bordered grid, all ones when open at the last {@link #prepareWalls}, else zero (shared, not a copy). */
    long[] openMask() {
        return openMask;
    }

    /** Copies passability minus the walls into the bordered grid; call after the walls are set. O(cells). */
    void prepareWalls() {
        int w = map.width();
        for (int y = 0; y < map.height(); y++) {
            for (int x = 0; x < w; x++) {
                int c = y * w + x;
                int p = pad(c);
                boolean on = map.isPassable(c) && !isWall(c);
                openMask[p] = on ? -1L : 0L;
            }
        }
    }

    /** A cell's index on the bordered grid. */
    int pad(int cell) {
        int w = map.width();
        return (cell / w + 1) * stride + cell % w + 1;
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
     * The least cost of a way from every cell to the nearest of {@code targets[0..count)} (a multi-source
     * search run to the end), counting the weights of the cells entered (target included, the start not),
     * into the returned buffer (valid until the next call; {@code Long.MAX_VALUE} where none). O(cells).
     */
    long[] waysTo(int[] targets, int count) {
        startWaysTo(targets, count);
        while (settleNext()) {
            // the whole search
        }
        return cost;
    }

    /**
     * Starts the least-cost search of {@link #waysTo(int[], int)} without running it: {@link #wayCost}
     * runs it only as far as the cells asked for need (exact costs, O(cells) in all). A cost is
     * {@code guarded x cells + length} with {@code length < cells}, so the search runs level by level of
     * guarded cells passed, each level a BFS in order of length that merges the ways arriving from the
     * level below (already in order of length) with its own queue: Dijkstra's order and costs without a
     * heap.
     */
    void startWaysTo(int[] targets, int count) {
        java.util.Arrays.fill(cost, Long.MAX_VALUE);
        settleStamp++;
        searchBase = 0;
        searchFrom = 0;
        searchHead = 0;
        searchTail = 0;
        searchAbove = 0;
        searchSeeds = 0;
        for (int i = 0; i < count; i++) {
            cost[targets[i]] = 0;
            level = put(level, searchSeeds++, targets[i]); // length 0
        }
    }

    /**
     * The least cost of a way from {@code cell} to the targets of the last {@link #startWaysTo}
     * ({@code Long.MAX_VALUE} where none), running the search on until that cell is settled. Once it is,
     * {@link #nextOnWay} is exact from it and from every cell of its way: the cells a way's cost depends
     * on are cheaper, so settled before it.
     */
    long wayCost(int cell) {
        while (settled[cell] != settleStamp && settleNext()) {
            // on until the cell is settled or the search is over (then it is out of reach)
        }
        return cost[cell];
    }

    /** Settles the next cell of the search (returns true), or finds the search over (false). */
    private boolean settleNext() {
        long cells = map.cells();
        while (true) {
            if (searchFrom >= searchSeeds && searchHead >= searchTail) {
                if (searchAbove == 0) {
                    searchSeeds = 0;
                    return false; // no way passes one more guarded cell: over
                }
                long[] swap = level;
                level = nextLevel;
                nextLevel = swap;
                searchSeeds = searchAbove;
                searchAbove = 0;
                searchFrom = 0;
                searchHead = 0;
                searchTail = 0;
                searchBase += cells;
            }
            long entry = searchHead == searchTail
                    || (searchFrom < searchSeeds && level[searchFrom] >>> 32 <= queue[searchHead] >>> 32)
                    ? level[searchFrom++] : queue[searchHead++];
            int c = (int) entry;
            long key = searchBase + (entry >>> 32);
            if (key != cost[c]) {
                continue; // a stale entry
            }
            settled[c] = settleStamp;
            boolean guard = isGuarded(c);
            long through = key + 1 + (guard ? cells : 0);
            long next = ((entry >>> 32) + 1) << 32;
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (through < cost[n]) {
                    cost[n] = through;
                    if (guard) {
                        nextLevel = put(nextLevel, searchAbove++, next | n);
                    } else {
                        queue = put(queue, searchTail++, next | n);
                    }
                }
            }
            return true;
        }
    }

    private static long[] put(long[] a, int at, long v) {
        long[] out = at == a.length ? java.util.Arrays.copyOf(a, Math.max(64, 2 * a.length)) : a;
        out[at] = v;
        return out;
    }

    /** Forgets the answers of {@link #shortestWayGuarded}: call when its target or the guards change. */
    void forgetShortestWays() {
        taintStamp += 2;
    }

    /**
     * Whether some shortest way on the static map from {@code cell} to the goal of {@code field} (its
     * distances) passes a guarded cell ({@link #guardAround}), the cell itself or the goal included. False
     * where the goal is out of reach. A depth-first walk down the shortest-way graph (neighbours one step
     * nearer the goal) that stops at the first guarded cell, remembering each cell's answer until
     * {@link #forgetShortestWays}: a cell no shortest way from which is guarded costs its whole cone of
     * shortest ways, once. O(cells) at worst, no allocation.
     */
    boolean shortestWayGuarded(int cell, org.areaprotection.grid.DistanceField field) {
        if (field.at(cell) == UNREACHABLE) {
            return false;
        }
        int yes = taintStamp + 1;
        int no = taintStamp;
        int top = 0;
        taintStack[top++] = cell;
        while (top > 0) {
            int c = taintStack[top - 1];
            if (taint[c] == yes || taint[c] == no) {
                top--;
                continue;
            }
            if (isGuarded(c)) {
                taint[c] = yes;
                top--;
                continue;
            }
            int nearer = field.at(c) - 1;
            int k = map.neighbours(c, nb);
            boolean guardedBelow = false;
            int unknown = -1;
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (field.at(n) == nearer) {
                    if (taint[n] == yes) {
                        guardedBelow = true;
                        break;
                    }
                    if (taint[n] != no && unknown < 0) {
                        unknown = n;
                    }
                }
            }
            if (guardedBelow) {
                taint[c] = yes;
                top--;
            } else if (unknown >= 0) {
                taintStack[top++] = unknown; // c is looked at again once that one is known
            } else {
                taint[c] = no;
                top--;
            }
        }
        return taint[cell] == yes;
    }

    /**
     * The next cell from {@code c} on a least-cost way to the targets of the last {@link #waysTo} or
     * {@link #startWaysTo} (the lowest-numbered on ties), -1 where none; after a {@code startWaysTo},
     * {@code c} must be settled ({@link #wayCost}).
     */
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
