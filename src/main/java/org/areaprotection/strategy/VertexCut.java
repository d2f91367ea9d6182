package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * Minimum vertex cuts on a grid map, by max-flow with vertex splitting: which cells must be held so
 * that no path leads from the <em>source</em> cells (ground the attackers own) to the active
 * <em>sink</em> cells (targets to seal). Used by {@link CutPlanner}.
 *
 * <p>The flow network is implicit in the grid ({@link SplitGrid}): every passable non-source cell is
 * split into an in-node and an out-node joined by a finite capacity, neighbour arcs are unbounded.
 *
 * <p>Capacities come in two stages. First every cell costs 1, so the flow counts cut cells and
 * augmenting paths are few. {@link #preferNarrowCells()} then scales the flow by {@code unit} and makes
 * a cell cost {@code unit + p(c)}, p(c) its number of passable neighbours (0..4), and augments on: with
 * {@code unit > 4 * budget} a cut with fewer cells still always costs less, and among the smallest cuts
 * the cheapest goes through the narrowest cells (the door itself rather than the room cell beside it).
 * The weights may as well be set before the first sink (as {@link CutPlanner} does): a cut of
 * {@code k <= budget} cells then costs less than {@code unit * (k + 1) <= unit * (budget + 1)} and one
 * of more cells at least that, so {@link #tryAddSink} keeps the same sinks, and the flow it ends with
 * is as maximum as the second stage's, so {@link #cutCells()} is the same; the weighted paths carry
 * whole cells, where a second stage pushes the weights' small remainders one path at a time.
 *
 * <p>The network is filled sink by sink ({@link #tryAddSink}): Ford-Fulkerson, augmenting a flow that
 * is maximum for the sinks added so far along residual paths found by a search backwards from the new
 * sink, best first by grid distance to the sources, which stays local to the sink's surroundings; a
 * sink that would push the cut over the budget is undone exactly. Searches that fail mark what they
 * saw as dead until the capacities change (pushes only shrink what the sources reach), so targets
 * inside an already sealed area cost nothing. (Dinic was measured first: on a 512 x 512 map its
 * global BFS phases made it three to five times slower.)
 * {@link #cutCells()} then returns the minimum cut nearest the sinks (the sink side of every maximum
 * flow is the same). Not thread-safe; one instance serves one planner, {@link #reset} between cuts.
 */
final class VertexCut {
    private static final int INF = SplitGrid.INF;

    private final GridMap map;
    private final int cells;
    private int budget;
    private int unit;
    /** The split grid: capacities, flows and residual arcs. */
    private final SplitGrid net;
    private boolean weighted;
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
    /**
     * Nodes known to have no residual path from a source, valid while {@code dead[x] == version}. A push
     * keeps them dead (see {@link #push}); only a change of capacities (a reset, the narrow-cell
     * weights) starts a new version. Skipping them changes no search's outcome: every predecessor of a
     * dead node is dead too, so the live nodes are found from live nodes in the same order.
     */
    private final int[] dead;
    private int version;
    private int versions;
    private final int[] single = new int[1];
    private int[] undo = new int[64];
    private int undoSize;
    private int[] starts = new int[16];
    /** The sinks added and kept since the last reset, in the order added. */
    private int[] sinkList = new int[16];
    private int sinkCount;

    /**
     * A network for {@code map} with no sources yet: its O(cells) arrays are allocated here once, and
     * {@link #reset} reuses them for every cut on the map (multi-stage plans many per run).
     */
    VertexCut(GridMap map) {
        this.map = map;
        this.cells = map.cells();
        this.net = new SplitGrid(map);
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
    VertexCut(GridMap map, boolean[] sources, int budget) {
        this(map);
        reset(sources, budget);
    }

    /**
     * Starts a new cut on the same map: no flow, no sinks, the given sources and budget. O(cells) for the
     * sources and their distances, flows cleared where the last cut pushed; no allocation; the network
     * is then exactly as a new one.
     *
     * @throws IllegalArgumentException on a negative or too large budget or a source array of the wrong length
     */
    void reset(boolean[] sources, int budget) {
        reset(sources, budget, false);
    }

    /**
     * {@link #reset(boolean[], int)}, and with {@code narrowCells} the network is as after a following
     * {@link #preferNarrowCells()}, its weights set in the same pass over the cells.
     */
    void reset(boolean[] sources, int budget, boolean narrowCells) {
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
        this.weighted = narrowCells;
        this.flow = 0;
        this.undoSize = 0;
        for (int i = 0; i < sinkCount; i++) {
            net.sink[sinkList[i]] = false;
        }
        sinkCount = 0;
        net.clearFlows();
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
            net.source[c] = s;
            net.cellCap[c] = !map.isPassable(c) ? 0 : s ? INF : narrowCells ? narrowCapacity(c) : 1;
            if (s) {
                toSource[c] = 0;
                queue[tail++] = c;
            } else {
                toSource[c] = INF;
            }
        }
        for (int head = 0; head < tail; head++) {
            int c = queue[head];
            for (int d = 0; d < 4; d++) {
                int v = net.nbr[4 * c + d];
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

    /** A plain cell's capacity under the narrow-cell weights: {@code unit} plus its passable neighbours. */
    private int narrowCapacity(int c) {
        return unit + net.narrow[c];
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
            if (net.cellCap[c] == 1) {
                net.cellCap[c] = narrowCapacity(c);
            }
        }
        net.scaleFlows(unit);
        flow *= unit;
        version = ++versions;
        int n = sinkCount;
        if (starts.length < n) {
            starts = new int[n];
        }
        for (int i = 0; i < n; i++) {
            starts[i] = sinkList[i];
        }
        Arrays.sort(starts, 0, n); // by cell, as a scan of the map gives them
        for (int i = 0; i < n; i++) {
            starts[i] = 2 * starts[i] + 1;
        }
        undoSize = 0;
        // sink by sink: once no path reaches a sink, none will (augmenting elsewhere only creates arcs
        // among nodes the sources already reach), so this ends at a maximum flow; the cut nearest the
        // sinks is the same for every maximum flow
        for (int i = 0; i < n; i++) {
            single[0] = starts[i];
            while (true) {
                int amount = augment(single, 1, INF);
                if (amount == 0) {
                    break;
                }
                flow += amount;
                undoSize = 0;
            }
        }
    }

    boolean isSink(int c) {
        return net.sink[c];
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
        if (net.sink[t] || net.source[t] || net.cellCap[t] == 0) {
            return net.sink[t];
        }
        net.sink[t] = true;
        undoSize = 0;
        long limit = overBudget();
        long gained = 0;
        while (flow + gained < limit) {
            single[0] = 2 * t + 1;
            int amount = augment(single, 1, limit - flow - gained);
            if (amount == 0) {
                flow += gained;
                if (sinkCount == sinkList.length) {
                    sinkList = Arrays.copyOf(sinkList, 2 * sinkCount);
                }
                sinkList[sinkCount++] = t;
                return true;
            }
            gained += amount;
        }
        for (int i = undoSize - 3; i >= 0; i -= 3) {
            net.apply(undo[i], undo[i + 1], -undo[i + 2]);
        }
        // the network is as it was, and so are the dead marks: a rejected sink's searches all succeeded,
        // so they marked nothing
        net.sink[t] = false;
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
        for (int i = 0; i < sinkCount; i++) {
            int o = 2 * sinkList[i] + 1;
            seen[o] = stamp;
            queue[tail++] = o;
        }
        while (head < tail) {
            int y = queue[head++];
            int c = y >> 1;
            if ((y & 1) == 1 && net.source[c]) {
                throw new IllegalStateException("the flow is not maximum: a source reaches a sink");
            }
            int k = net.predecessors(y);
            for (int i = 0; i < k; i++) {
                int p = net.predNode[i];
                if (seen[p] != stamp) {
                    seen[p] = stamp;
                    queue[tail++] = p;
                }
            }
        }
        int n = 0;
        int[] cut = new int[16];
        for (int i = 0; i < tail; i++) { // the out-nodes reached, rather than a scan of the map
            int y = queue[i];
            int c = y >> 1;
            if ((y & 1) == 1 && net.cellCap[c] != 0 && !net.source[c] && seen[2 * c] != stamp) {
                if (n == cut.length) {
                    cut = Arrays.copyOf(cut, 2 * n);
                }
                cut[n++] = c;
            }
        }
        Arrays.sort(cut, 0, n);
        return Arrays.copyOf(cut, n);
    }

    /**
     * Searches backwards from the given sink out-nodes for a residual path from a source cell, best
     * first by the grid distance to the sources (any augmenting path keeps Ford-Fulkerson exact; the
     * guide keeps the search close to a straight line on open ground), and augments along the first one
     * found by its bottleneck (at most {@code limit}), logging it for undoing. A search that fails has
     * seen every node from which a start is reachable; those are marked dead until the capacities change.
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
            int k = net.predecessors(y);
            for (int i = 0; i < k; i++) {
                int p = net.predNode[i];
                if (seen[p] == stamp || dead[p] == version) {
                    continue;
                }
                int h = toSource[p >> 1];
                if (h == INF) {
                    continue;
                }
                seen[p] = stamp;
                via[p] = y;
                viaArc[p] = net.predArc[i];
                if ((p & 1) == 1 && net.source[p >> 1]) {
                    clearBuckets(Math.min(lo, h), hi, seenCount);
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

    /**
     * Empties the buckets {@code lo..hi} of a search that queued {@code seenCount} nodes: only those
     * nodes' buckets can hold any, so when they are fewer than the buckets only theirs are cleared.
     */
    private void clearBuckets(int lo, int hi, int seenCount) {
        if (seenCount < hi - lo) {
            for (int i = 0; i < seenCount; i++) {
                bucketHead[toSource[queue[i] >> 1]] = -1;
            }
        } else {
            Arrays.fill(bucketHead, lo, hi + 1, -1);
        }
    }

    /** Pushes along the recorded path from out(source) {@code from} to a start (whose via is -1). */
    private int push(int from, long limit) {
        long amount = limit;
        for (int p = from; via[p] >= 0; p = via[p]) {
            amount = Math.min(amount, net.residual(p, viaArc[p]));
        }
        int a = (int) amount;
        for (int p = from; via[p] >= 0; p = via[p]) {
            net.apply(p, viaArc[p], a);
            if (undoSize + 3 > undo.length) {
                undo = Arrays.copyOf(undo, 2 * undo.length);
            }
            undo[undoSize++] = p;
            undo[undoSize++] = viaArc[p];
            undo[undoSize++] = a;
        }
        // no new version: the nodes known dead stay dead. Before the push, the set A of nodes a source
        // reaches has no residual arc leaving it; the path lies in A, so the reverse arcs it creates join
        // nodes of A and the push only removes arcs elsewhere: A can only shrink
        return a;
    }
}
