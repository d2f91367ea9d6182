package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;

/**
 * Shortest paths on the static map that avoid a forbidden set F: the bottleneck strategy's estimate of
 * where each attacker walks (the paper's findShortestPaths).
 *
 * <p>A bidirectional breadth-first search that stops when the two sides meet, so it explores about half
 * the cells a one-sided search would. Neighbours are taken in the fixed order of
 * {@link GridMap#neighbours} (up, left, right, down), a cell keeps the parent that reached it first and
 * the sides alternate by a fixed rule, so a path is a deterministic function of (map, F, start, goal). It reads no cached distance field: an allocation costs no per-target field of
 * the size of the map, and its paths do not depend on what another run happened to cache. Every
 * per-cell record is a primitive array sized once: the BFS marks what each side has seen in a bit set per
 * side and clears the words it touched afterwards (O(cells reached)), A* tells current records from stale
 * ones by a search-id stamp. When a search fails, the components of the map without F are labelled (once until F changes), so
 * the many searches that fail after a door is closed cost O(1) each.
 *
 * <p>Constructed {@code guided}, it finds another shortest path instead, by A* with the Manhattan
 * heuristic (consistent on a 4-connected grid, so the first time the goal is taken its g is the distance).
 * On such a grid f = g + h changes by 0 or 2 with every move, so the open list is two stacks (f and f + 2);
 * within one f the cell pushed last is taken first, which follows one straight run towards the goal on
 * an open map: it explores about as many cells as the path is long where the BFS explores the disc
 * around it. Ties are thus a fixed function of (map, F, start, goal) too, but not the BFS's.
 *
 * <p>The start is never blocked (an attacker may stand on a forbidden cell); a forbidden goal has no path.
 * Not thread-safe; one estimator per allocation.
 */
final class PathEstimator {
    private final GridMap map;
    private final boolean[] forbidden;
    private int version;
    private final int[] component;
    private int labelledVersion = -1;
    private final int[] queue;
    private final int[] queueF;
    private final int[] queueB;
    private final int[] columnF; // column of each queueF entry: no division per cell
    private final int[] columnB;
    // A* only (guided, or distance): per cell, state[2c] (search id << 2) | the direction it was reached by
    // (0 up, 1 left, 2 right, 3 down: the parent is the cell one step back), state[2c + 1] the search id
    // once expanded.
    private final int[] state;
    // bit per cell: impassable or in F
    private final long[] closed;
    // The bidirectional BFS's marks: per side, a bit per cell set when it is closed or seen by that side
    // (closedF for the start side, closedB for the goal side), equal to closed between searches, so that
    // the inner loop reads two bit sets of cells / 8 bytes each (cache-sized) instead of a per-cell int
    // array; the direction that reached a cell goes to a byte per cell and side (written, read back only
    // along the path). A search resets the words of the cells it queued to closed's.
    private final long[] closedF;
    private final long[] closedB;
    private final byte[] dirF;
    private final byte[] dirB;
    private static final int[] DX = {0, -1, 1, 0}; // column change per direction
    private final int[] back; // cell offset from a cell to its parent, per direction
    private int meetU;
    private int meetV;
    private int searchId;
    private final boolean guided;
    private int[] g; // A* only (guided, or distance): cost from the start, valid where state[2c] holds the search id

    /** An estimator by bidirectional BFS, or with {@code guided} by A*; O(cells) memory, allocated once. */
    PathEstimator(GridMap map, boolean guided) {
        this.map = map;
        this.guided = guided;
        this.g = guided ? new int[map.cells()] : null;
        int cells = map.cells();
        forbidden = new boolean[cells];
        component = new int[cells];
        queue = new int[cells];
        queueF = new int[cells];
        queueB = new int[cells];
        columnF = new int[cells];
        columnB = new int[cells];
        state = new int[2 * cells];
        closed = new long[(cells + 63) >>> 6];
        for (int c = 0; c < cells; c++) {
            if (!map.isPassable(c)) {
                closed[c >>> 6] |= 1L << c;
            }
        }
        closedF = closed.clone();
        closedB = closed.clone();
        dirF = new byte[cells];
        dirB = new byte[cells];
        int w = map.width();
        back = new int[] {w, 1, -1, -w};
    }

    /** Whether paths are found by A* rather than by the bidirectional BFS. */
    boolean guided() {
        return guided;
    }

    boolean isForbidden(int cell) {
        return forbidden[cell];
    }

    /** Adds (or with {@code on == false} removes) cells to F. */
    void setForbidden(int[] cells, boolean on) {
        for (int c : cells) {
            forbidden[c] = on;
            if (on || !map.isPassable(c)) {
                closed[c >>> 6] |= 1L << c;
            } else {
                closed[c >>> 6] &= ~(1L << c);
            }
            closedF[c >>> 6] = closed[c >>> 6];
            closedB[c >>> 6] = closed[c >>> 6];
        }
        version++;
    }

    /**
     * A shortest path from {@code start} to {@code goal} avoiding F, as its cells from start to goal
     * inclusive (a fresh array), or {@code null} when F or the map cut them apart.
     */
    int[] path(int start, int goal) {
        if (start == goal) {
            return new int[] {start};
        }
        if (forbidden[goal] || !map.isPassable(goal) || !map.isPassable(start)) {
            return null;
        }
        if (labelledVersion == version && !forbidden[start] && component[start] != component[goal]) {
            return null;
        }
        if (!(guided ? searchGuided(start, goal) : search(start, goal))) {
            if (labelledVersion != version) {
                label();
            }
            return null;
        }
        if (guided) {
            int[] out = new int[g[goal] + 1];
            int i = out.length - 1;
            for (int c = goal; ; c = parent(c, 0)) {
                out[i--] = c;
                if (c == start) {
                    break;
                }
            }
            return out;
        }
        // meetU was reached from the start side, meetV from the goal side, and they are adjacent
        int len = 1;
        for (int c = meetU; c != start; c = parentF(c)) {
            len++;
        }
        for (int c = meetV; c != goal; c = parentB(c)) {
            len++;
        }
        int[] out = new int[len + 1];
        int i = 0;
        for (int c = meetU; c != start; c = parentF(c)) {
            i++;
        }
        int j = i;
        for (int c = meetU; ; c = parentF(c)) {
            out[j--] = c;
            if (c == start) {
                break;
            }
        }
        j = i + 1;
        for (int c = meetV; ; c = parentB(c)) {
            out[j++] = c;
            if (c == goal) {
                break;
            }
        }
        return out;
    }

    /**
     * The length of a shortest path from {@code start} to {@code goal} avoiding F, in moves, or -1 when F
     * or the map cut them apart: exactly {@code path(start, goal).length - 1} (or -1 for null), found by
     * A* with the Manhattan heuristic, which on a map whose shortest path is not much longer than the
     * Manhattan distance explores about as many cells as the path has, where the bidirectional BFS
     * explores the disc around it. For a caller that needs the length first and the path only sometimes.
     */
    int distance(int start, int goal) {
        if (start == goal) {
            return 0;
        }
        if (forbidden[goal] || !map.isPassable(goal) || !map.isPassable(start)) {
            return -1;
        }
        if (labelledVersion == version && !forbidden[start] && component[start] != component[goal]) {
            return -1;
        }
        if (g == null) {
            g = new int[map.cells()];
        }
        if (!searchGuided(start, goal)) {
            if (labelledVersion != version) {
                label();
            }
            return -1;
        }
        return g[goal];
    }

    /** The cell that reached {@code c} in the current A* search. */
    private int parent(int c, int side) {
        return c + back[state[2 * c + side] & 3];
    }

    /** The cell that reached {@code c} from the start side in the last bidirectional BFS. */
    private int parentF(int c) {
        return c + back[dirF[c]];
    }

    /** The cell that reached {@code c} from the goal side in the last bidirectional BFS. */
    private int parentB(int c) {
        return c + back[dirB[c]];
    }

    /**
     * Bidirectional BFS: whole layers, the side with the smaller frontier first (the start side on a
     * tie). The first edge found between a cell seen from one side and a cell seen from the other closes
     * a shortest path: with layers a and b complete and no meeting yet, every path is longer than a + b,
     * and the new edge gives exactly a + b + 1. Sets meetU (start side) and meetV (goal side).
     */
    private boolean search(int start, int goal) {
        int fHead = 0;
        int fTail = 0;
        int bHead = 0;
        int bTail = 0;
        int w = map.width();
        int cells = map.cells();
        closedF[start >>> 6] |= 1L << start;
        columnF[fTail] = start % w;
        queueF[fTail++] = start;
        closedB[goal >>> 6] |= 1L << goal;
        columnB[bTail] = goal % w;
        queueB[bTail++] = goal;
        boolean met = false;
        while (fHead < fTail && bHead < bTail) {
            boolean forward = fTail - fHead <= bTail - bHead;
            // the same loop for either side. A cell the other side has seen is open (not a wall, not in F: no
            // side sees such a cell but its own root) and never seen by this side (it would have met), so
            // "not in own, in other's" is "seen by the other side" as the order of the checks had it
            long[] own = forward ? closedF : closedB;
            long[] other = forward ? closedB : closedF;
            byte[] dir = forward ? dirF : dirB;
            int[] q = forward ? queueF : queueB;
            int[] col = forward ? columnF : columnB;
            int head = forward ? fHead : bHead;
            int tail = forward ? fTail : bTail;
            int end = tail;
            search:
            for (; head < end; head++) {
                int c = q[head];
                int x = col[head];
                // neighbours in the fixed order up, left, right, down, as GridMap.neighbours gives them
                for (int d = 0; d < 4; d++) {
                    int v = step(c, x, d, w, cells);
                    if (v < 0) {
                        continue;
                    }
                    long bit = 1L << v;
                    int word = v >>> 6;
                    if ((own[word] & bit) != 0) {
                        continue; // blocked, forbidden or seen by this side
                    }
                    if ((other[word] & bit) != 0) {
                        meetU = forward ? c : v;
                        meetV = forward ? v : c;
                        met = true;
                        break search;
                    }
                    own[word] |= bit;
                    dir[v] = (byte) d;
                    col[tail] = x + DX[d];
                    q[tail++] = v;
                }
            }
            if (forward) {
                fHead = head;
                fTail = tail;
            } else {
                bHead = head;
                bTail = tail;
            }
            if (met) {
                break;
            }
        }
        // back to closed: every queued cell's word (this restores a forbidden start's bit too)
        for (int i = 0; i < fTail; i++) {
            int word = queueF[i] >>> 6;
            closedF[word] = closed[word];
        }
        for (int i = 0; i < bTail; i++) {
            int word = queueB[i] >>> 6;
            closedB[word] = closed[word];
        }
        return met;
    }

    /**
     * A* from start to goal with h = Manhattan distance; true when the goal was reached (its parents lead
     * back to the start on side 0 and g[goal] is the distance). state[2c] marks a cell seen (with the
     * direction it was reached by), state[2c + 1] a cell expanded. Each of the two stacks holds a cell at
     * most once per f (a cell is pushed again only with a smaller g), so cells entries suffice.
     */
    private boolean searchGuided(int start, int goal) {
        int id = nextId() << 2;
        int w = map.width();
        int cells = map.cells();
        int gx = goal % w;
        int gy = goal / w;
        int[] cur = queueF;
        int[] next = queueB;
        int curN = 0;
        int nextN = 0;
        int curF = Math.abs(start % w - gx) + Math.abs(start / w - gy);
        state[2 * start] = id;
        g[start] = 0;
        cur[curN++] = start;
        while (true) {
            if (curN == 0) {
                if (nextN == 0) {
                    return false;
                }
                int[] t = cur;
                cur = next;
                next = t;
                curN = nextN;
                nextN = 0;
                curF += 2;
            }
            int c = cur[--curN];
            if (state[2 * c + 1] == id) {
                continue; // already expanded from a smaller f
            }
            if (c == goal) {
                return true;
            }
            state[2 * c + 1] = id;
            int x = c % w;
            int ng = g[c] + 1;
            for (int dir = 0; dir < 4; dir++) {
                int v = step(c, x, dir, w, cells);
                if (v < 0) {
                    continue;
                }
                int vx = x + DX[dir];
                if ((closed[v >>> 6] & (1L << v)) != 0 || state[2 * v + 1] == id) {
                    continue; // blocked, forbidden or expanded
                }
                if ((state[2 * v] & ~3) == id && g[v] <= ng) {
                    continue;
                }
                state[2 * v] = id | dir;
                g[v] = ng;
                int fv = ng + Math.abs(vx - gx) + Math.abs(v / w - gy);
                if (fv == curF) {
                    cur[curN++] = v;
                } else {
                    next[nextN++] = v;
                }
            }
        }
    }

    /** The neighbour of c (column x) in direction dir (0 up, 1 left, 2 right, 3 down), or -1 off the map. */
    private static int step(int c, int x, int dir, int w, int cells) {
        switch (dir) {
            case 0:
                return c < w ? -1 : c - w;
            case 1:
                return x == 0 ? -1 : c - 1;
            case 2:
                return x == w - 1 ? -1 : c + 1;
            default:
                return c + w >= cells ? -1 : c + w;
        }
    }

    /** Labels the components of (passable minus F), 4-connected. */
    private void label() {
        Components.label(map, c -> forbidden[c], component, null, queue);
        labelledVersion = version;
    }

    /** The next search id, below 2^29 so that it fits beside a direction; the states are cleared on wrap. */
    private int nextId() {
        if (++searchId == 1 << 29) {
            Arrays.fill(state, 0);
            searchId = 1;
        }
        return searchId;
    }
}
