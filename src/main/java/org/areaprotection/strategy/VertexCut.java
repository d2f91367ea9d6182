package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * Minimum vertex cuts on a grid map, by max-flow with vertex splitting: which cells must be held so
 * that no path leads from the <em>source</em> cells (ground the attackers own) to the active
 * <em>sink</em> cells (targets to seal). Used by {@link CutPlanner}.
 *
 * <p>The flow network is implicit in the grid, so a 512 x 512 map needs no object per cell and no arc
 * lists: every passable non-source cell c is split into {@code in(c) -> out(c)} with a finite capacity;
 * neighbour arcs {@code out(u) -> in(v)} are unbounded; the super-source feeds {@code out(s)} of every
 * source cell, and {@code out(t)} of every active sink feeds the super-sink. Flows live in two int
 * arrays (per cell, per cell and direction).
 *
 * <p>Capacities come in two stages. First every cell costs 1, so the flow counts cut cells and
 * augmenting paths are few. {@link #preferNarrowCells()} then scales the flow by {@code unit} and makes
 * a cell cost {@code unit + p(c)}, p(c) its number of passable neighbours (0..4), and augments on: with
 * {@code unit > 4 * budget} a cut with fewer cells still always costs less, and among the smallest cuts
 * the cheapest goes through the narrowest cells (the door itself rather than the room cell beside it).
 *
 * <p>The network is filled sink by sink ({@link #tryAddSink}): Ford-Fulkerson, augmenting a flow that
 * is maximum for the sinks added so far along residual paths found by a search backwards from the new
 * sink, best first by grid distance to the sources, which stays local to the sink's surroundings; a
 * sink that would push the cut over the budget is undone exactly. Searches that fail mark what they
 * saw as dead until the flow changes, so targets inside an already sealed area cost nothing. (Dinic
 * was measured first: on a 512 x 512 map its global BFS phases made it three to five times slower.)
 * {@link #cutCells()} then returns the minimum cut nearest the sinks (the sink side of every maximum
 * flow is the same). Not thread-safe; one instance serves one allocation.
 */
final class VertexCut {
    private static final int INF = Integer.MAX_VALUE / 2;
    /** Direction d of a neighbour: 0 up, 1 left, 2 right, 3 down; OPP[d] is the way back. */
    private static final int[] OPP = {3, 2, 1, 0};

    private final GridMap map;
    private final int cells;
    private int budget;
    private int unit;
    /** Per cell and direction the passable neighbour, or -1; and per cell the count: fixed by the map. */
    private final int[] nbr;
    private final int[] narrow;
    private final boolean[] source;
    private final boolean[] sink;
    private final int[] cellCap;
    private boolean weighted;
    private final int[] cellFlow;
    private final int[] edgeFlow;
    private long flow;

    /** Grid distance from each cell to the nearest source cell (INF if none): the search's guide. */
    private final int[] toSource;

    // scratch, per node (in(c) = 2c, out(c) = 2c + 1); stamps only grow, so nothing is cleared per reset
    private final int[] queue;
    private final int[] seen;
    private int stamp;
    private final int[] via;
    private final byte[] viaArc;
    private final int[] bucketHead;
    private final int[] nextInBucket;
    /** Nodes known to have no residual path from a source, valid while {@code dead[x] == version}. */
    private final int[] dead;
    private int version;
    private int versions;
    private final int[] single = new int[1];
    private final int[] predNode = new int[8];
    private final byte[] predArc = new byte[8];
    private int[] undo = new int[64];
    private int undoSize;
    private int[] starts = new int[16];

    /**
     * A network for {@code map} with no sources yet: its O(cells) arrays are allocated here once, and
     * {@link #reset} reuses them for every cut on the map (multi-stage plans many per run).
     */
    VertexCut(GridMap map) {
        this.map = map;
        this.cells = map.cells();
        this.source = new boolean[cells];
        this.sink = new boolean[cells];
        this.nbr = new int[4 * cells];
        this.cellCap = new int[cells];
        this.narrow = new int[cells];
        this.cellFlow = new int[cells];
        this.edgeFlow = new int[4 * cells];
        int[] out = new int[4];
        int w = map.width();
        for (int c = 0; c < cells; c++) {
            if (!map.isPassable(c)) {
                Arrays.fill(nbr, 4 * c, 4 * c + 4, -1);
                continue;
            }
            int x = c % w;
            nbr[4 * c] = c >= w && map.isPassable(c - w) ? c - w : -1;
            nbr[4 * c + 1] = x > 0 && map.isPassable(c - 1) ? c - 1 : -1;
            nbr[4 * c + 2] = x < w - 1 && map.isPassable(c + 1) ? c + 1 : -1;
            nbr[4 * c + 3] = c + w < cells && map.isPassable(c + w) ? c + w : -1;
            narrow[c] = map.neighbours(c, out);
        }
        int nodes = 2 * cells;
        this.queue = new int[nodes];
        this.seen = new int[nodes];
        this.via = new int[nodes];
        this.viaArc = new byte[nodes];
        this.dead = new int[nodes];
        this.nextInBucket = new int[nodes];
        this.toSource = new int[cells];
        this.bucketHead = new int[cells + 2];
        Arrays.fill(bucketHead, -1);
    }

    /**
     * @param source cells the attackers own; they can be neither held nor cut
     * @param budget the largest cut (in cells) the caller can man; fixes the tie-break weights
     */
    VertexCut(GridMap map, boolean[] source, int budget) {
        this(map);
        reset(source, budget);
    }

    /**
     * Starts a new cut on the same map: no flow, no sinks, the given sources and budget. O(cells), no
     * allocation; the network is then exactly as a new one.
     *
     * @throws IllegalArgumentException on a negative or too large budget or a source array of the wrong length
     */
    void reset(boolean[] sources, int budget) {
        if (budget < 0) {
            throw new IllegalArgumentException("budget must not be negative, got " + budget);
        }
        if (sources.length != cells) {
            throw new IllegalArgumentException("source has " + sources.length + " entries for " + cells + " cells");
        }
        if ((long) 5 * (budget + 2) * (budget + 2) > INF / 4) {
            throw new IllegalArgumentException("budget too large: " + budget);
        }
        this.budget = budget;
        this.unit = 5 * (budget + 2);
        this.weighted = false;
        this.flow = 0;
        this.undoSize = 0;
        Arrays.fill(sink, false);
        Arrays.fill(cellFlow, 0);
        Arrays.fill(edgeFlow, 0);
        Arrays.fill(toSource, INF);
        if (versions > Integer.MAX_VALUE / 2) {
            Arrays.fill(dead, 0);
            versions = 0;
        }
        if (stamp > Integer.MAX_VALUE / 2) {
            Arrays.fill(seen, 0);
            stamp = 0;
        }
        version = ++versions;
        int tail = 0;
        for (int c = 0; c < cells; c++) {
            boolean s = sources[c] && map.isPassable(c);
            source[c] = s;
            cellCap[c] = !map.isPassable(c) ? 0 : s ? INF : 1;
            if (s) {
                toSource[c] = 0;
                queue[tail++] = c;
            }
        }
        for (int head = 0; head < tail; head++) {
            int c = queue[head];
            for (int d = 0; d < 4; d++) {
                int v = nbr[4 * c + d];
                if (v >= 0 && toSource[v] == INF) {
                    toSource[v] = toSource[c] + 1;
                    queue[tail++] = v;
                }
            }
        }
    }

    /** The flow value: cut cells, or after {@link #preferNarrowCells()} {@code unit} per cell plus tie-breaks. */
    long flow() {
        return flow;
    }

    /** Cells of the cheapest cut for the current (maximum) flow. */
    int cutSize() {
        return (int) (weighted ? flow / unit : flow);
    }

    /** The flow value at which a cut needs more than {@code budget} cells. */
    long overBudget() {
        return weighted ? (long) unit * (budget + 1) : budget + 1;
    }

    /**
     * Switches to the capacities that prefer narrow cells (scaling the current flow, which stays
     * feasible) and augments to a maximum flow again. The sinks and the cut size stay; the cut may move
     * to narrower cells. Call once the flow is maximum.
     */
    void preferNarrowCells() {
        if (weighted) {
            return;
        }
        weighted = true;
        for (int c = 0; c < cells; c++) {
            if (cellCap[c] == 1) {
                cellCap[c] = unit + narrow[c];
                cellFlow[c] *= unit;
            }
        }
        for (int i = 0; i < edgeFlow.length; i++) {
            edgeFlow[i] *= unit;
        }
        flow *= unit;
        version = ++versions;
        int n = 0;
        for (int c = 0; c < cells; c++) {
            if (sink[c]) {
                if (n == starts.length) {
                    starts = Arrays.copyOf(starts, 2 * n);
                }
                starts[n++] = 2 * c + 1;
            }
        }
        undoSize = 0;
        while (true) {
            int amount = augment(starts, n, INF);
            if (amount == 0) {
                break;
            }
            flow += amount;
            undoSize = 0;
        }
    }

    boolean isSink(int c) {
        return sink[c];
    }

    /**
     * Adds sink {@code t} to a network whose flow is maximum for the sinks active now, and keeps it when
     * all the active sinks together can then be sealed with at most {@code budget} cells; otherwise the
     * network is restored exactly (flows and sinks) and false returned.
     *
     * <p>Augmenting paths can only end at the new sink: the set X the super-source reaches in the
     * residual network has no residual arc leaving it before the sink is added, and augmenting inside X
     * creates only arcs inside X, so a search backwards from {@code t} finds every path that exists.
     */
    boolean tryAddSink(int t) {
        if (sink[t] || source[t] || cellCap[t] == 0) {
            return sink[t];
        }
        sink[t] = true;
        undoSize = 0;
        int before = version;
        long limit = overBudget();
        long gained = 0;
        while (flow + gained < limit) {
            single[0] = 2 * t + 1;
            int amount = augment(single, 1, limit - flow - gained);
            if (amount == 0) {
                flow += gained;
                return true;
            }
            gained += amount;
        }
        for (int i = undoSize - 3; i >= 0; i -= 3) {
            apply(undo[i], undo[i + 1], -undo[i + 2]);
        }
        version = before; // the network is as it was, so what was known dead then is dead again
        sink[t] = false;
        return false;
    }

    /**
     * The minimum cut nearest the sinks for the current maximum flow: the cells c whose {@code out(c)}
     * reaches the super-sink in the residual network while {@code in(c)} does not. Sorted by cell.
     *
     * @throws IllegalStateException if the flow is not maximum (the source still reaches the sink)
     */
    int[] cutCells() {
        stamp++;
        int head = 0;
        int tail = 0;
        for (int c = 0; c < cells; c++) {
            if (sink[c]) {
                int o = 2 * c + 1;
                seen[o] = stamp;
                queue[tail++] = o;
            }
        }
        while (head < tail) {
            int y = queue[head++];
            int c = y >> 1;
            if ((y & 1) == 1 && source[c]) {
                throw new IllegalStateException("the flow is not maximum: a source reaches a sink");
            }
            int k = predecessors(y);
            for (int i = 0; i < k; i++) {
                int p = predNode[i];
                if (seen[p] != stamp) {
                    seen[p] = stamp;
                    queue[tail++] = p;
                }
            }
        }
        int n = 0;
        int[] cut = new int[16];
        for (int c = 0; c < cells; c++) {
            if (cellCap[c] != 0 && !source[c] && seen[2 * c + 1] == stamp && seen[2 * c] != stamp) {
                if (n == cut.length) {
                    cut = Arrays.copyOf(cut, 2 * n);
                }
                cut[n++] = c;
            }
        }
        return Arrays.copyOf(cut, n);
    }

    // --- residual network -------------------------------------------------------------------------

    /**
     * Residual capacity of arc k of node x (0 when the arc is absent). Arcs of in(c): 0 the cell arc,
     * 1 + d the reverse of {@code out(nb_d) -> in(c)}; of out(c): d to {@code in(nb_d)}, 4 the reverse
     * cell arc, 5 to the super-sink.
     */
    private int residual(int x, int k) {
        int c = x >> 1;
        if ((x & 1) == 0) {
            if (k == 0) {
                return cellCap[c] - cellFlow[c];
            }
            int u = nbr[4 * c + k - 1];
            return u < 0 ? 0 : edgeFlow[4 * u + OPP[k - 1]];
        }
        if (k < 4) {
            int v = nbr[4 * c + k];
            return v < 0 || source[v] ? 0 : INF;
        }
        if (k == 4) {
            return source[c] ? 0 : cellFlow[c];
        }
        return sink[c] ? INF : 0;
    }

    private void apply(int x, int k, int amount) {
        int c = x >> 1;
        if ((x & 1) == 0) {
            if (k == 0) {
                cellFlow[c] += amount;
            } else {
                int d = k - 1;
                edgeFlow[4 * nbr[4 * c + d] + OPP[d]] -= amount;
            }
        } else if (k < 4) {
            edgeFlow[4 * c + k] += amount;
        } else if (k == 4) {
            cellFlow[c] -= amount;
        }
    }

    /**
     * Searches backwards from the given sink out-nodes for a residual path from a source cell, best
     * first by the grid distance to the sources (any augmenting path keeps Ford-Fulkerson exact; the
     * guide keeps the search close to a straight line on open ground), and augments along the first one
     * found by its bottleneck (at most {@code limit}), logging it for undoing. A search that fails has
     * seen every node from which a start is reachable; those are marked dead until the flow changes.
     *
     * @return the amount pushed, 0 if no path exists
     */
    private int augment(int[] starts, int count, long limit) {
        stamp++;
        int seenCount = 0;
        int lo = Integer.MAX_VALUE;
        int hi = -1;
        for (int i = 0; i < count; i++) {
            int start = starts[i];
            int h = toSource[start >> 1];
            if (dead[start] == version || h == INF || seen[start] == stamp) {
                continue;
            }
            seen[start] = stamp;
            via[start] = -1;
            queue[seenCount++] = start;
            nextInBucket[start] = bucketHead[h];
            bucketHead[h] = start;
            lo = Math.min(lo, h);
            hi = Math.max(hi, h);
        }
        while (true) {
            while (lo <= hi && bucketHead[lo] < 0) {
                lo++;
            }
            if (lo > hi) {
                break;
            }
            int y = bucketHead[lo];
            bucketHead[lo] = nextInBucket[y];
            int k = predecessors(y);
            for (int i = 0; i < k; i++) {
                int p = predNode[i];
                if (seen[p] == stamp || dead[p] == version) {
                    continue;
                }
                int h = toSource[p >> 1];
                if (h == INF) {
                    continue;
                }
                seen[p] = stamp;
                via[p] = y;
                viaArc[p] = predArc[i];
                if ((p & 1) == 1 && source[p >> 1]) {
                    Arrays.fill(bucketHead, Math.min(lo, h), hi + 1, -1);
                    return push(p, limit);
                }
                queue[seenCount++] = p;
                nextInBucket[p] = bucketHead[h];
                bucketHead[h] = p;
                if (h < lo) {
                    lo = h;
                }
                if (h > hi) {
                    hi = h;
                }
            }
        }
        for (int i = 0; i < seenCount; i++) {
            dead[queue[i]] = version;
        }
        return 0;
    }

    /** Pushes along the recorded path from out(source) {@code from} to a start (whose via is -1). */
    private int push(int from, long limit) {
        long amount = limit;
        for (int p = from; via[p] >= 0; p = via[p]) {
            amount = Math.min(amount, residual(p, viaArc[p]));
        }
        int a = (int) amount;
        for (int p = from; via[p] >= 0; p = via[p]) {
            apply(p, viaArc[p], a);
            if (undoSize + 3 > undo.length) {
                undo = Arrays.copyOf(undo, 2 * undo.length);
            }
            undo[undoSize++] = p;
            undo[undoSize++] = viaArc[p];
            undo[undoSize++] = a;
        }
        version = ++versions;
        return a;
    }

    /**
     * Fills {@code predNode}/{@code predArc} with the nodes p having a residual arc p -> y (and that arc's
     * index among p's arcs); returns how many. Source cells' out-nodes are fed by the super-source, which
     * is left implicit.
     */
    private int predecessors(int y) {
        int c = y >> 1;
        int k = 0;
        if ((y & 1) == 0) {
            // in(c): from out(u) over the neighbour arc u -> c; from out(c) over the reverse cell arc
            for (int d = 0; d < 4; d++) {
                int u = nbr[4 * c + d];
                if (u >= 0) {
                    predNode[k] = 2 * u + 1;
                    predArc[k++] = (byte) OPP[d];
                }
            }
            if (cellFlow[c] > 0) {
                predNode[k] = y + 1;
                predArc[k++] = 4;
            }
        } else if (!source[c]) {
            // out(c): from in(c) over the cell arc; from in(v) over the reverse of out(c) -> in(v)
            if (cellFlow[c] < cellCap[c]) {
                predNode[k] = y - 1;
                predArc[k++] = 0;
            }
            for (int d = 0; d < 4; d++) {
                int v = nbr[4 * c + d];
                if (v >= 0 && !source[v] && edgeFlow[4 * c + d] > 0) {
                    predNode[k] = 2 * v;
                    predArc[k++] = (byte) (1 + OPP[d]);
                }
            }
        }
        return k;
    }
}
