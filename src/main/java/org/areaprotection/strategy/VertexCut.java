package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * Minimum vertex cuts on a grid map, by max-flow with vertex splitting: which cells must be held so
 * that no path leads from the <em>source</em> cells (ground the attackers own) to the active
 * <em>sink</em> cells (targets to seal). Used by {@link CutPlanner}.
 *
 * <p>The flow network is implicit in the grid, so a 512 x 512 map needs no object per cell and no arc
 * lists: every passable non-source cell c is split into {@code in(c) -> out(c)} with capacity
 * {@code unit + p(c)}, where p(c), the number of passable neighbours (0..4), is a tie-break that makes
 * the cheapest cut go through the narrowest cells (the door itself rather than the room cell beside
 * it); {@code unit > 4 * (budget + 1)}, so among cuts of at most {@code budget + 1} cells a cut with
 * fewer cells always costs less. Neighbour arcs {@code out(u) -> in(v)} are unbounded; the super-source
 * feeds {@code out(s)} of every source cell, and {@code out(t)} of every active sink feeds the
 * super-sink. Flows live in two int arrays (per cell, per cell and direction).
 *
 * <p>Two ways to fill the network, both exact max-flow algorithms:
 * <ul>
 * <li>{@link #maxFlow}: Dinic (BFS levels, iterative blocking-flow DFS with current-arc pointers),
 *     stopping once the flow reaches a limit;</li>
 * <li>{@link #tryAddSink}: adds one sink to a network whose flow is maximum and augments along
 *     shortest residual paths found by a BFS backwards from that sink, which stays local to the sink's
 *     surroundings; undone exactly when the cut would exceed the budget.</li>
 * </ul>
 * {@link #cutCells()} then returns the minimum cut nearest the sinks. Not thread-safe; one instance
 * serves one allocation.
 */
final class VertexCut {
    private static final int INF = Integer.MAX_VALUE / 2;
    /** Direction d of a neighbour: 0 up, 1 left, 2 right, 3 down; OPP[d] is the way back. */
    private static final int[] OPP = {3, 2, 1, 0};

    private final int cells;
    private final int budget;
    private final int unit;
    private final int[] nbr;
    private final boolean[] source;
    private final int[] sourceList;
    private final boolean[] sink;
    private final int[] cellCap;
    private final int[] cellFlow;
    private final int[] edgeFlow;
    private final int nodeS;
    private final int nodeT;
    private long flow;

    // scratch, per node (2 * cells + 2)
    private final int[] level;
    private final int[] iter;
    private final int[] queue;
    private final int[] pathNode;
    private final int[] pathArc;
    private final int[] seen;
    private int stamp;
    private final int[] via;
    private final byte[] viaArc;
    private int[] undo = new int[64];
    private int undoSize;

    /**
     * @param source cells the attackers own; they can be neither held nor cut
     * @param budget the largest cut (in cells) the caller can man; fixes the tie-break weights
     */
    VertexCut(GridMap map, boolean[] source, int budget) {
        if (budget < 0) {
            throw new IllegalArgumentException("budget must not be negative, got " + budget);
        }
        this.cells = map.cells();
        if (source.length != cells) {
            throw new IllegalArgumentException("source has " + source.length + " entries for " + cells + " cells");
        }
        if ((long) 5 * (budget + 2) * (budget + 2) > INF / 4) {
            throw new IllegalArgumentException("budget too large: " + budget);
        }
        this.budget = budget;
        this.unit = 5 * (budget + 2);
        this.source = source.clone();
        this.sink = new boolean[cells];
        this.nbr = new int[4 * cells];
        this.cellCap = new int[cells];
        this.cellFlow = new int[cells];
        this.edgeFlow = new int[4 * cells];
        int[] out = new int[4];
        int w = map.width();
        int sources = 0;
        for (int c = 0; c < cells; c++) {
            if (!map.isPassable(c)) {
                Arrays.fill(nbr, 4 * c, 4 * c + 4, -1);
                this.source[c] = false;
                continue;
            }
            int x = c % w;
            nbr[4 * c] = c >= w && map.isPassable(c - w) ? c - w : -1;
            nbr[4 * c + 1] = x > 0 && map.isPassable(c - 1) ? c - 1 : -1;
            nbr[4 * c + 2] = x < w - 1 && map.isPassable(c + 1) ? c + 1 : -1;
            nbr[4 * c + 3] = c + w < cells && map.isPassable(c + w) ? c + w : -1;
            cellCap[c] = this.source[c] ? INF : unit + map.neighbours(c, out);
            if (this.source[c]) {
                sources++;
            }
        }
        this.sourceList = new int[sources];
        for (int c = 0, i = 0; c < cells; c++) {
            if (this.source[c]) {
                sourceList[i++] = c;
            }
        }
        int nodes = 2 * cells + 2;
        this.nodeS = 2 * cells;
        this.nodeT = 2 * cells + 1;
        this.level = new int[nodes];
        this.iter = new int[nodes];
        this.queue = new int[nodes];
        this.pathNode = new int[nodes + 1];
        this.pathArc = new int[nodes + 1];
        this.seen = new int[nodes];
        this.via = new int[nodes];
        this.viaArc = new byte[nodes];
    }

    /** Flow value in cut units: the cheapest cut sealing the active sinks has {@code flow / unit} cells. */
    long flow() {
        return flow;
    }

    /** Cells of the cheapest cut for the current (maximum) flow, i.e. {@code flow() / unit}. */
    int cutSize() {
        return (int) (flow / unit);
    }

    /** The flow value at which a cut needs more than {@code budget} cells. */
    long overBudget() {
        return (long) unit * (budget + 1);
    }

    boolean isSink(int c) {
        return sink[c];
    }

    /**
     * Activates {@code sinks} (passable non-source cells) and runs Dinic until the flow is maximum or
     * reaches {@code limit} flow units. A flow below {@link #overBudget()} on return is maximum.
     *
     * @return the flow value
     */
    long maxFlow(int[] sinks, long limit) {
        for (int t : sinks) {
            activate(t);
        }
        while (flow < limit && levels()) {
            flow += blockingFlow(limit - flow);
        }
        return flow;
    }

    /** Removes all flow and all sinks. */
    void clear() {
        Arrays.fill(cellFlow, 0);
        Arrays.fill(edgeFlow, 0);
        Arrays.fill(sink, false);
        flow = 0;
    }

    /**
     * Adds sink {@code t} to a network whose flow is maximum for the sinks active now, and keeps it when
     * all the active sinks together can then be sealed with at most {@code budget} cells; otherwise the
     * network is restored exactly (flows and sinks) and false returned.
     *
     * <p>Augmenting paths can only end at the new sink: the set X the super-source reaches in the
     * residual network has no residual arc leaving it before the sink is added, and augmenting inside X
     * creates only arcs inside X, so a BFS backwards from {@code t} finds every path that exists.
     */
    boolean tryAddSink(int t) {
        if (sink[t] || source[t] || cellCap[t] == 0) {
            return sink[t];
        }
        sink[t] = true;
        undoSize = 0;
        long limit = overBudget();
        long gained = 0;
        while (flow + gained < limit) {
            int amount = augmentTowards(t, limit - flow - gained);
            if (amount == 0) {
                flow += gained;
                return true;
            }
            gained += amount;
        }
        for (int i = undoSize - 3; i >= 0; i -= 3) {
            apply(undo[i], undo[i + 1], -undo[i + 2]);
        }
        sink[t] = false;
        return false;
    }

    private void activate(int t) {
        if (t < 0 || t >= cells || cellCap[t] == 0) {
            throw new IllegalArgumentException("sink " + t + " is not a passable cell");
        }
        if (!source[t]) {
            sink[t] = true;
        }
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
            tail = predecessors(y, tail, false);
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

    private int arcCount(int x) {
        return x == nodeS ? sourceList.length : (x & 1) == 0 ? 5 : 6;
    }

    /** Head of arc k of node x. Arcs of in(c): 0 cell arc, 1 + d reverse of out(nb_d) -> in(c); of out(c): d to in(nb_d), 4 reverse cell arc, 5 to the sink. */
    private int head(int x, int k) {
        if (x == nodeS) {
            return 2 * sourceList[k] + 1;
        }
        int c = x >> 1;
        if ((x & 1) == 0) {
            return k == 0 ? x + 1 : 2 * nbr[4 * c + k - 1] + 1;
        }
        if (k < 4) {
            return 2 * nbr[4 * c + k];
        }
        return k == 4 ? x - 1 : nodeT;
    }

    /** Residual capacity of arc k of node x (0 when the arc is absent). */
    private int residual(int x, int k) {
        if (x == nodeS) {
            return INF;
        }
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
        if (x == nodeS) {
            return;
        }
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

    /** BFS levels from the super-source over residual arcs; true if the super-sink is reached. */
    private boolean levels() {
        Arrays.fill(level, -1);
        int head = 0;
        int tail = 0;
        level[nodeS] = 0;
        queue[tail++] = nodeS;
        int sinkLevel = Integer.MAX_VALUE;
        while (head < tail) {
            int x = queue[head++];
            if (level[x] >= sinkLevel) {
                break;
            }
            int arcs = arcCount(x);
            for (int k = 0; k < arcs; k++) {
                if (residual(x, k) > 0) {
                    int y = head(x, k);
                    if (level[y] < 0) {
                        level[y] = level[x] + 1;
                        if (y == nodeT) {
                            sinkLevel = level[y];
                        } else {
                            queue[tail++] = y;
                        }
                    }
                }
            }
        }
        return level[nodeT] >= 0;
    }

    /** One Dinic phase: augments along level-increasing paths until none is left or {@code limit} is pushed. */
    private long blockingFlow(long limit) {
        Arrays.fill(iter, 0);
        long pushed = 0;
        int top = 0;
        pathNode[0] = nodeS;
        while (pushed < limit) {
            int x = pathNode[top];
            if (x == nodeT) {
                long amount = limit - pushed;
                for (int i = 0; i < top; i++) {
                    amount = Math.min(amount, residual(pathNode[i], pathArc[i]));
                }
                for (int i = 0; i < top; i++) {
                    apply(pathNode[i], pathArc[i], (int) amount);
                }
                pushed += amount;
                top = 0;
                continue;
            }
            int arcs = arcCount(x);
            boolean advanced = false;
            while (iter[x] < arcs) {
                int k = iter[x];
                if (residual(x, k) > 0) {
                    int y = head(x, k);
                    if (level[y] == level[x] + 1) {
                        pathArc[top] = k;
                        pathNode[++top] = y;
                        advanced = true;
                        break;
                    }
                }
                iter[x]++;
            }
            if (!advanced) {
                if (top == 0) {
                    break;
                }
                level[x] = -1; // dead end for the rest of the phase
                top--;
                iter[pathNode[top]]++;
            }
        }
        return pushed;
    }

    /**
     * Breadth-first search backwards from {@code out(t)} for a residual path from a source cell; augments
     * along the first one found by its bottleneck (at most {@code limit}) and logs it for undoing.
     *
     * @return the amount pushed, 0 if no path exists
     */
    private int augmentTowards(int t, long limit) {
        stamp++;
        int start = 2 * t + 1;
        seen[start] = stamp;
        queue[0] = start;
        int head = 0;
        int tail = 1;
        while (head < tail) {
            int y = queue[head++];
            int before = tail;
            tail = predecessors(y, tail, true);
            for (int i = before; i < tail; i++) {
                int p = queue[i];
                if ((p & 1) == 1 && source[p >> 1]) {
                    return push(p, start, limit);
                }
            }
        }
        return 0;
    }

    private int push(int from, int to, long limit) {
        long amount = limit;
        for (int p = from; p != to; p = via[p]) {
            amount = Math.min(amount, residual(p, viaArc[p]));
        }
        int a = (int) amount;
        for (int p = from; p != to; p = via[p]) {
            apply(p, viaArc[p], a);
            if (undoSize + 3 > undo.length) {
                undo = Arrays.copyOf(undo, 2 * undo.length);
            }
            undo[undoSize++] = p;
            undo[undoSize++] = viaArc[p];
            undo[undoSize++] = a;
        }
        return a;
    }

    /**
     * Appends to the queue the not yet seen nodes p with a residual arc p -> y (marking them seen and,
     * when {@code track}, remembering the arc), and returns the new tail. Source cells' out-nodes are
     * fed by the super-source, which is left implicit.
     */
    private int predecessors(int y, int tail, boolean track) {
        int c = y >> 1;
        if ((y & 1) == 0) {
            // in(c): from out(u) over the neighbour arc u -> c; from out(c) over the reverse cell arc
            for (int d = 0; d < 4; d++) {
                int u = nbr[4 * c + d];
                if (u >= 0) {
                    tail = visit(2 * u + 1, OPP[d], y, tail, track);
                }
            }
            if (cellFlow[c] > 0) {
                tail = visit(y + 1, 4, y, tail, track);
            }
        } else {
            if (source[c]) {
                return tail;
            }
            // out(c): from in(c) over the cell arc; from in(v) over the reverse of out(c) -> in(v)
            if (cellFlow[c] < cellCap[c]) {
                tail = visit(y - 1, 0, y, tail, track);
            }
            for (int d = 0; d < 4; d++) {
                int v = nbr[4 * c + d];
                if (v >= 0 && !source[v] && edgeFlow[4 * c + d] > 0) {
                    tail = visit(2 * v, 1 + OPP[d], y, tail, track);
                }
            }
        }
        return tail;
    }

    private int visit(int p, int arc, int y, int tail, boolean track) {
        if (seen[p] == stamp) {
            return tail;
        }
        seen[p] = stamp;
        if (track) {
            via[p] = y;
            viaArc[p] = (byte) arc;
        }
        queue[tail] = p;
        return tail + 1;
    }
}
