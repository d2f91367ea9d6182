package org.areaprotection.prototype;

import java.util.Arrays;

/**
 * The prototype's path search ({@code LRAstar} at 9fd796d) with its exact draws, on int arrays.
 *
 * <p>Its rules, which differ from a textbook A*: the heuristic is the BFS distance to the goal on the
 * static grid (a BFS that draws from the map's generator first); the open list is scanned in insertion
 * order and the first node of smallest g + h wins; a generated neighbour's g is overwritten with
 * g(parent) + 1 even when it is already open or closed (an open node keeps its place, so its f may
 * change), but nothing is reopened; the goal test happens when the goal is generated, before the
 * passability test, so an occupied goal still ends the search; the first expansion generates only
 * empty cells; later ones accept empty cells and team-mates' cells that are not some agent's
 * destination. With no path the agent moves at random among its empty neighbours and staying.
 *
 * <p>The open list is a binary heap keyed by (f, insertion number) with lazy deletion, which selects
 * exactly the node the linear scan selects. A search that has expanded {@link #budget} nodes checks by
 * a flood fill (order-independent) whether it can succeed at all; when it cannot, the expansions it
 * would still make are counted instead of played and the generator skips their draws (exact; see
 * {@link LcgIndex#clean}). Expected cost O(e log e) for e expansions, O(component) for a failing search.
 */
final class Search {
    private static final byte NONE = 0;
    private static final byte OPEN = 1;
    private static final byte CLOSED = 2;

    private final Board board;
    private final StaticGrid grid;
    private final int[] touched;
    private final int[] g;
    private final int[] seq;
    private final int[] prev;
    private final byte[] state;
    private int[] seqNode = new int[64];
    private long[] heap = new long[64];
    private int heapSize;
    private int stamp;
    private final int[] nb = new int[4];
    private final int[] flood;
    private final int[] floodSeen;
    private int floodStamp;
    long searches;
    long expansions;
    long skippedFailures;

    /** False plays every failing search node by node (for tests: the shortcut must not change anything). */
    private final boolean shortcut;

    Search(Board board, boolean shortcut) {
        this.board = board;
        this.shortcut = shortcut;
        this.grid = board.grid;
        int n = grid.cells;
        touched = new int[n];
        g = new int[n];
        seq = new int[n];
        prev = new int[n];
        state = new byte[n];
        flood = new int[n + 1];
        floodSeen = new int[n];
    }

    /** Expansions after which a search checks whether it can succeed at all. */
    private static int budget(int h) {
        return 2048 + 16 * Math.min(h, 1 << 20);
    }

    /**
     * Plans for {@code agent} standing on {@code start} towards {@code target} (not start). Writes the
     * path into {@code out} (grown if needed; first step first) and returns it with its length in
     * {@link #length}.
     *
     * @param agentRandom the agent's own {@code Random(100)}, used only for the random move
     */
    int[] plan(int agent, int start, int target, JavaRandom agentRandom, int[] out) {
        searches++;
        board.drawBfs(target);
        int[] h = grid.field(target);
        long before = board.mapRandom.state();
        // an agent whose last search failed usually fails again (walled in): decide by the flood first
        boolean floodFirst = shortcut && (failedLast(agent) || sealed(agent, start, target));
        int result = floodFirst ? UNDECIDED : astar(agent, start, target, h, shortcut ? budget(h[start]) : Integer.MAX_VALUE);
        if (result == UNDECIDED) {
            if (canReach(agent, start, target)) {
                result = astar(agent, start, target, h, Integer.MAX_VALUE);
            } else {
                long draws = failureDraws;
                inProgress = false;
                board.mapRandom.restore(before);
                if (LcgIndex.clean(before, draws)) {
                    board.mapRandom.skip(draws);
                    skippedFailures++;
                    result = NOT_FOUND;
                } else {
                    result = astarFromScratch(agent, start, target, h);
                }
            }
        }
        setFailedLast(agent, result != FOUND);
        if (result == FOUND) {
            int len = 0;
            for (int c = target; c != start; c = prev[c]) {
                len++;
            }
            if (out.length < len) {
                out = new int[Math.max(len, out.length * 2)];
            }
            int i = len;
            int c = target;
            out[--i] = c;
            for (c = prev[c]; c != start; c = prev[c]) {
                out[--i] = c;
            }
            length = len;
            return out;
        }
        int k = board.neighbours(start, true, nb);
        int pick = agentRandom.nextInt(k + 1);
        out[0] = pick < k ? nb[pick] : start;
        length = 1;
        return out;
    }

    private boolean[] failed = new boolean[0];

    private boolean failedLast(int agent) {
        return agent < failed.length && failed[agent];
    }

    private void setFailedLast(int agent, boolean value) {
        if (agent >= failed.length) {
            failed = Arrays.copyOf(failed, Math.max(agent + 1, 2 * failed.length));
        }
        failed[agent] = value;
    }

    /** Length of the path {@link #plan} returned last. */
    int length;

    private static final int FOUND = 1;
    private static final int NOT_FOUND = 2;
    private static final int UNDECIDED = 3;
    private long failureDraws;
    /** Whether the current search's arrays hold a search in progress that {@link #astar} may resume. */
    private boolean inProgress;
    private int tms;

    private int astarFromScratch(int agent, int start, int target, int[] h) {
        inProgress = false;
        return astar(agent, start, target, h, Integer.MAX_VALUE);
    }

    /**
     * Runs (or, after an UNDECIDED return, resumes) the search. Returns UNDECIDED once it has made
     * {@code budget} expansions without ending.
     */
    private int astar(int agent, int start, int target, int[] h, int budget) {
        if (!inProgress) {
            if (++stamp == 0) {
                Arrays.fill(touched, 0);
                stamp = 1;
            }
            heapSize = 0;
            nextSeq = 0;
            tms = 0;
            touch(start);
            g[start] = 0;
            open(start, start);
            push(0, seq[start]);
            inProgress = true;
        }
        int done = 0;
        while (true) {
            int q = popMin(h, start);
            if (q < 0) {
                inProgress = false;
                return NOT_FOUND;
            }
            state[q] = CLOSED;
            expansions++;
            int k = board.neighbours(q, tms == 0, nb);
            int gq = g[q];
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (n == target) {
                    prev[target] = q;
                    inProgress = false;
                    return FOUND;
                }
                int occ = board.occupant[n];
                if (occ == Board.EMPTY || (board.sameTeam(occ, agent) && !board.isDestination(n))) {
                    if (touched[n] != stamp) {
                        touch(n);
                    }
                    int oldF = f(n, h, start);
                    g[n] = gq + 1;
                    if (state[n] == OPEN) {
                        int newF = f(n, h, start);
                        if (newF != oldF) {
                            push(newF, seq[n]);
                        }
                    } else if (state[n] == NONE) {
                        open(n, q);
                        push(f(n, h, start), seq[n]);
                    }
                }
            }
            tms++;
            if (++done >= budget) {
                return UNDECIDED;
            }
        }
    }

    private int nextSeq;

    private void touch(int c) {
        touched[c] = stamp;
        state[c] = NONE;
        g[c] = StaticGrid.INFINITY;
    }

    private void open(int c, int parent) {
        state[c] = OPEN;
        prev[c] = parent;
        if (nextSeq == seqNode.length) {
            seqNode = Arrays.copyOf(seqNode, nextSeq * 2);
        }
        seq[c] = nextSeq;
        seqNode[nextSeq++] = c;
    }

    /**
     * f as the prototype's scan compares it, capped at its INFINITY: the scan starts from INFINITY with
     * a strict comparison, so among nodes at or above it the first one stays.
     */
    private int f(int c, int[] h, int start) {
        return Math.min(g[c] + h[c], StaticGrid.INFINITY);
    }

    private void push(int f, int s) {
        if (heapSize == heap.length) {
            heap = Arrays.copyOf(heap, heapSize * 2);
        }
        long key = ((long) f << 32) | s;
        int i = heapSize++;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (heap[parent] <= key) {
                break;
            }
            heap[i] = heap[parent];
            i = parent;
        }
        heap[i] = key;
    }

    /** The open node the prototype's linear scan would pick, removed; -1 when the open list is empty. */
    private int popMin(int[] h, int start) {
        while (heapSize > 0) {
            long top = heap[0];
            long last = heap[--heapSize];
            int i = 0;
            while (true) {
                int child = 2 * i + 1;
                if (child >= heapSize) {
                    break;
                }
                if (child + 1 < heapSize && heap[child + 1] < heap[child]) {
                    child++;
                }
                if (heap[child] >= last) {
                    break;
                }
                heap[i] = heap[child];
                i = child;
            }
            if (heapSize > 0) {
                heap[i] = last;
            }
            int node = seqNode[(int) top];
            int keyF = (int) (top >>> 32);
            if (state[node] == OPEN && (node == start ? 0 : f(node, h, start)) == keyF) {
                return node;
            }
        }
        return -1;
    }

    /**
     * A sufficient condition for failure, O(1): the target is generated only from start (when it is an
     * empty neighbour) or from an accepted cell next to it; no such cell means the search must fail.
     */
    private boolean sealed(int agent, int start, int target) {
        int k = grid.neighbours(target, nb);
        for (int i = 0; i < k; i++) {
            int n = nb[i];
            int occ = board.occupant[n];
            if (n == start ? board.occupant[target] == Board.EMPTY
                    : occ == Board.EMPTY || (board.sameTeam(occ, agent) && !board.isDestination(n))) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether the search from start can generate the target at all, decided without its order: the
     * nodes it expands are start and the cells reachable from start's empty neighbours through
     * acceptable cells; it succeeds iff the target is in one of their neighbour lists. Leaves in
     * {@link #failureDraws} the values a failing search draws (one shuffle per expansion).
     */
    private boolean canReach(int agent, int start, int target) {
        if (++floodStamp == 0) {
            Arrays.fill(floodSeen, 0);
            floodStamp = 1;
        }
        int tail = 0;
        floodSeen[start] = floodStamp;
        int k = grid.neighbours(start, nb);
        int empty = 0;
        for (int i = 0; i < k; i++) {
            int n = nb[i];
            if (board.occupant[n] != Board.EMPTY) {
                continue;
            }
            empty++;
            if (n == target) {
                return true;
            }
            if (floodSeen[n] != floodStamp) {
                floodSeen[n] = floodStamp;
                flood[tail++] = n;
            }
        }
        long draws = JavaRandom.shuffleDraws(empty);
        while (tail > 0) {
            int q = flood[--tail];
            k = grid.neighbours(q, nb);
            draws += JavaRandom.shuffleDraws(k);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (n == target) {
                    return true;
                }
                if (floodSeen[n] == floodStamp) {
                    continue;
                }
                int occ = board.occupant[n];
                if (occ == Board.EMPTY || (board.sameTeam(occ, agent) && !board.isDestination(n))) {
                    floodSeen[n] = floodStamp;
                    flood[tail++] = n;
                }
            }
        }
        failureDraws = draws;
        return false;
    }
}
