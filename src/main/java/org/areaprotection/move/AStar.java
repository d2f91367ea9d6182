package org.areaprotection.move;

import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LongIntHeap;

/**
 * A* on the 4-connected grid with dense int nodes, for one run at a time.
 *
 * <p>Why this form is fast: every per-node record (state stamp, g, parent) lives side by side in one
 * primitive array sized once per map, so relaxing a neighbour touches one cache line of records; a
 * search-id stamp tells current records from stale ones, so starting a search clears nothing and a search
 * costs only what it visits. The open list is one reusable binary
 * heap of primitive keys ({@link LongIntHeap}). Blocked cells are given as arrays too: the mover's one byte of codes per
 * cell with the bits that block ({@link MoverCells#planBlock}), or the occupant of each cell with the
 * range of agent ids that count as obstacles and an optional stamp array of extra blocked cells.
 *
 * <p>The heuristic is the exact static-map distance to the goal, read from the goal's BFS field or from
 * {@link LazyDistances} (the same values), or, for runs with too many goals to keep a field each, the
 * larger of the Manhattan distance and the distance to the nearest of the team's goals. All are
 * consistent, so a node is final when popped. Ties on f go to the smaller h (the deeper node), then by the binary heap's own order: a
 * fixed rule, so searches are deterministic.
 */
final class AStar {
    private final GridMap map;
    /*
     * Node records, three ints per cell: [3c] the state stamp (2 * search id: reached in this search, g and
     * parent valid; 2 * search id + 1: expanded), [3c + 1] g, [3c + 2] parent.
     */
    private final int[] rec;
    private int searchId;
    private final LongIntHeap open = new LongIntHeap(256);
    private long expanded;

    AStar(GridMap map) {
        this.map = map;
        rec = new int[3 * map.cells()];
    }

    /** Total nodes expanded by this instance, for benchmarks. */
    long expanded() {
        return expanded;
    }

    /**
     * Finds a shortest path for the request (see {@link SearchRequest} for what blocks and the heuristic).
     * The start is never blocked. The path is written reversed into {@code out}: {@code out[0]} is the
     * goal and {@code out[len - 1]} the first step, so following it pops from the end.
     *
     * @return the path length in moves (0 when start == goal), or -1 when no path exists; when the
     *     returned length exceeds {@code out.length} nothing is written and the caller must grow the
     *     buffer to at least that size and search again
     */
    int search(SearchRequest r, int[] out) {
        int start = r.start;
        int goal = r.goal;
        if (start == goal) {
            return 0;
        }
        this.field = r.field;
        this.withManhattan = r.withManhattan;
        this.lazy = r.lazy;
        this.slot = r.slot;
        this.occupant = r.occupant;
        this.blockLo = r.blockLo;
        this.blockHi = r.blockHi;
        this.extra = r.extra;
        this.extraStamp = r.extraStamp;
        this.codes = r.codes;
        this.codeMask = r.codeMask;
        this.gx = goal % map.width();
        this.gy = goal / map.width();
        boundaryLen = 0;
        exploredLen = 0;
        regionFromSeal = false;
        int h0 = h(start, Math.abs(start % map.width() - gx) + Math.abs(start / map.width() - gy));
        if (h0 == DistanceFields.UNREACHABLE) {
            return -1; // static: no agent's move changes it
        }
        if (blocked(goal)) {
            boundary[boundaryLen++] = goal;
            return -1;
        }
        int id = nextId();
        int reached = 2 * id;
        int done = reached + 1;
        this.reachedStamp = reached;
        rec[3 * start] = reached;
        rec[3 * start + 1] = 0;
        rec[3 * start + 2] = -1;
        sealBegun = false;
        sealMet = false;
        if (nextToBlocked(goal) && goalSealed(goal, SEAL_CHECK_MIN)) {
            return failed(start, goal); // a goal walled in by agents, told by a few cells' look instead of SEAL_CHECK_MIN expansions
        }
        open.clear();
        int w = map.width();
        int cells = map.cells();
        push(h0, h0, start);
        long expandedAtStart = expanded;
        long nextSealCheck = SEAL_CHECK_FACTOR * (long) h0 + SEAL_CHECK_MIN;
        while (open.size() > 0) {
            int c = open.pop();
            if (rec[3 * c] == done) {
                continue;
            }
            rec[3 * c] = done;
            if (exploredLen < explored.length) {
                explored[exploredLen] = c;
            }
            exploredLen++;
            if (++expanded - expandedAtStart == nextSealCheck) {
                if (goalSealed(goal, (int) Math.min(nextSealCheck, cells))) {
                    return failed(start, goal);
                }
                nextSealCheck = sealMet ? Long.MAX_VALUE : 2 * nextSealCheck; // met: the goal is reachable
            }
            if (c == goal) {
                return writePath(start, goal, out);
            }
            int gc = rec[3 * c + 1] + 1;
            // the four neighbours in the fixed order up, left, right, down; blocked cells need no test of
            // their own, since every heuristic marks them UNREACHABLE; the neighbours' Manhattan distances
            // follow from the cell's by one step, with no division per neighbour
            int y = c / w;
            int x = c - y * w;
            int dx = Math.abs(x - gx);
            int dy = Math.abs(y - gy);
            if (c >= w) {
                relax(c - w, c, gc, reached, dx + Math.abs(y - 1 - gy));
            }
            if (x > 0) {
                relax(c - 1, c, gc, reached, Math.abs(x - 1 - gx) + dy);
            }
            if (x < w - 1) {
                relax(c + 1, c, gc, reached, Math.abs(x + 1 - gx) + dy);
            }
            if (c + w < cells) {
                relax(c + w, c, gc, reached, dx + Math.abs(y + 1 - gy));
            }
        }
        return failed(start, goal);
    }

    // the current search's inputs, so that relax needs few arguments
    private DistanceField field;
    private boolean withManhattan;
    private int gx;
    private int gy;
    private LazyDistances lazy;
    private int slot;
    private int[] occupant;
    private int blockLo;
    private int blockHi;
    private int[] extra;
    private int extraStamp;
    private byte[] codes;
    private int codeMask;

    /** The heuristic of cell {@code v}, whose Manhattan distance to the goal is {@code manhattan}. */
    private int h(int v, int manhattan) {
        if (field == null) {
            return lazy.distance(slot, v);
        }
        int hv = field.at(v);
        if (withManhattan && hv != DistanceFields.UNREACHABLE && manhattan > hv) {
            hv = manhattan;
        }
        return hv;
    }

    private void relax(int v, int c, int gc, int reached, int manhattan) {
        int r = 3 * v;
        int state = rec[r];
        if (state == reached + 1 || (state == reached && rec[r + 1] <= gc)) {
            return;
        }
        if (blocked(v)) {
            if (boundaryLen < boundary.length) {
                boundary[boundaryLen] = v;
            }
            boundaryLen++; // counted past the buffer: the failure then has no certificate
            return;
        }
        int hv = h(v, manhattan);
        if (hv == DistanceFields.UNREACHABLE) {
            return;
        }
        rec[r] = reached;
        rec[r + 1] = gc;
        rec[r + 2] = c;
        push(gc + hv, hv, v);
    }

    /*
     * Fast failure when the goal is sealed in a small pocket. A search that fails explores the start's whole
     * component, which on a large map is most of the map, while the goal's side may be a handful of cells
     * (a target walled in by agents). So once a search has expanded SEAL_CHECK_FACTOR times its
     * heuristic estimate (plus SEAL_CHECK_MIN), and again each time it doubles that, a breadth-first search
     * from the goal over the same open cells goes on until it holds as many cells as the forward search
     * has expanded, and tells whether the goal's side is closed off from the start. The breadth-first
     * search resumes where the last check of the same search stopped (nothing that blocks changes during a
     * search), and it ends for good once it meets a cell the forward search has reached: the goal is then
     * reachable, so no later check could find it sealed. A failure then costs about twice the smaller
     * side, and a search that succeeds pays for the goal's side only until the two searches meet. The
     * answer is exact (no path exists exactly when the goal's side closes without touching a cell reached
     * from the start), so the search result is the same as without the check.
     */
    private static final int SEAL_CHECK_FACTOR = 4;
    private static final int SEAL_CHECK_MIN = 64;
    private int[] sealMark;
    private int[] sealQueue;
    private final int[] sealNeighbours = new int[4];
    private int sealStamp;
    private int reachedStamp; // the current search's stamp of a reached (not yet expanded) record
    // the current search's breadth-first search from the goal, resumed by each check
    private boolean sealBegun;
    private boolean sealMet;   // it met a cell reached from the start: the goal is reachable
    private int sealHead;
    private int sealTail;
    private int sealWallCount;

    /**
     * True when the cells open from {@code goal} close off, within {@code limit} cells, without meeting a
     * cell the current search has reached from its start (the start among them). Resumes the current
     * search's earlier look; false at once after it has met the forward search.
     */
    private boolean goalSealed(int goal, int limit) {
        if (sealMet) {
            return false;
        }
        if (!sealBegun) {
            newSealStamp();
            sealBegun = true;
            sealHead = 0;
            sealTail = 0;
            sealWallCount = 0;
            sealMark[goal] = sealStamp;
            sealQueue[sealTail++] = goal;
        }
        int stamp = sealStamp;
        int reached = reachedStamp;
        int head = sealHead;
        int tail = sealTail;
        int walls = sealWallCount;
        try {
            while (head < tail) {
                if (tail > limit) {
                    return false; // the goal's side is not small: let the forward search go on
                }
                int c = sealQueue[head++];
                int k = map.neighbours(c, sealNeighbours); // passable ones
                for (int i = 0; i < k; i++) {
                    int n = sealNeighbours[i];
                    if (sealMark[n] != stamp) {
                        sealMark[n] = stamp; // a blocked cell too: each wall cell is listed once
                        int state = rec[3 * n];
                        if (state == reached || state == reached + 1) {
                            sealMet = true; // the start, or a cell the search reached from it: the goal is reachable
                            return false;
                        }
                        if (!blocked(n)) {
                            sealQueue[tail++] = n;
                        } else {
                            if (walls < sealWalls.length) {
                                sealWalls[walls] = n;
                            }
                            walls++;
                        }
                    }
                }
            }
        } finally {
            sealHead = head;
            sealTail = tail;
            sealWallCount = walls;
        }
        // the pocket's wall of agents is the failure's certificate, in place of the forward search's
        int[] t = boundary;
        boundary = sealWalls;
        sealWalls = t;
        boundaryLen = walls;
        regionFromSeal = true;
        return true;
    }

    /*
     * The certificate of the last failed search: the cells that blocked it other than static obstacles,
     * those next to the side it closed off (the start's component explored, or the goal's pocket), each
     * once, less those the side encloses ({@link WallTightening}). While each stays blocked, and start and goal stay,
     * the same search fails again: that side can only shrink. MAX_BOUNDARY bounds it (counted before
     * duplicates are dropped); a failure with more has none.
     */
    static final int MAX_BOUNDARY = 512;
    private int[] boundary = new int[MAX_BOUNDARY];
    private int[] sealWalls = new int[MAX_BOUNDARY];
    private int boundaryLen;

    /**
     * After a search that returned -1: the number of cells in its certificate, copied into {@code out}
     * (length at least {@link #MAX_BOUNDARY}), or -1 when it had more than that. A certificate of 0 cells
     * (goal unreachable on the static map) holds for good. Undefined after a search that succeeded.
     */
    int failureCertificate(int[] out) {
        if (boundaryLen > boundary.length) {
            return -1;
        }
        System.arraycopy(boundary, 0, out, 0, boundaryLen);
        return boundaryLen;
    }

    /*
     * The region of the last failed search: the cells of the side it closed off (the start's component, all
     * of it expanded, or the goal's pocket, all of it in the seal check's queue) with the blocked cells it
     * encloses ({@link WallTightening}), of which the certificate is the wall. A static wall or a certificate cell is next to every region cell's neighbour outside it,
     * so while the certificate's cells stay blocked no path leaves or enters the region, whoever searches.
     */
    static final int MAX_REGION = 4096;
    private final int[] explored = new int[MAX_REGION];
    private int exploredLen;
    private boolean regionFromSeal;

    /**
     * After a search that returned -1 with a certificate ({@link #failureCertificate} not -1): the cells
     * of the side it closed off, copied into {@code out} (length at least {@link #MAX_REGION}), or -1 when
     * there were more than that, or none was explored (the goal blocked, or unreachable on the static map).
     */
    int failureRegion(int[] out) {
        int[] cells = regionFromSeal ? sealQueue : explored;
        int len = regionFromSeal ? sealTail : exploredLen;
        if (len == 0 || len > MAX_REGION) {
            return -1;
        }
        System.arraycopy(cells, 0, out, 0, len);
        return len;
    }

    /** Tightens the failed search's wall ({@link WallTightening}); returns -1, the search's result. O(wall). */
    private int failed(int start, int goal) {
        if (boundaryLen > boundary.length) {
            return -1; // no certificate
        }
        long lengths;
        if (regionFromSeal) {
            // the goal's pocket and its wall carry the look's stamp, each wall cell listed once
            lengths = WallTightening.tighten(map, boundary, boundaryLen, true, sealMark, sealStamp, rec, -1, sealQueue, sealTail,
                    start, goal, sealNeighbours);
            sealTail = (int) lengths;
        } else {
            // the start's side is its cells expanded; the wall is marked with a fresh stamp of the look's array
            int stamp = newSealStamp(); // first: it makes the array
            lengths = WallTightening.tighten(map, boundary, boundaryLen, false, sealMark, stamp, rec, reachedStamp + 1,
                    explored, exploredLen, start, goal, sealNeighbours);
            exploredLen = (int) lengths;
        }
        boundaryLen = (int) (lengths >>> 32);
        return -1;
    }

    /** A stamp no cell of {@code sealMark} carries (the arrays made on first use). */
    private int newSealStamp() {
        if (sealMark == null) {
            sealMark = new int[map.cells()];
            sealQueue = new int[map.cells()];
        }
        if (++sealStamp == Integer.MAX_VALUE) {
            java.util.Arrays.fill(sealMark, 0);
            sealStamp = 1;
        }
        return sealStamp;
    }

    /** Whether a 4-neighbour of {@code c} is blocked by an agent or a mark (a cheap hint that c may be walled in). */
    private boolean nextToBlocked(int c) {
        int w = map.width();
        int x = c % w;
        return (c >= w && blocked(c - w))
                || (x > 0 && blocked(c - 1))
                || (x < w - 1 && blocked(c + 1))
                || (c + w < map.cells() && blocked(c + w));
    }

    /** Whether the request blocks {@code c}: one byte read when it gives the mover's codes, else its occupant range and marks. */
    private boolean blocked(int c) {
        byte[] k = codes;
        if (k != null) {
            return (k[c] & codeMask) != 0;
        }
        int o = occupant[c];
        return (o >= blockLo && o < blockHi) || (extra != null && extra[c] == extraStamp);
    }

    private int writePath(int start, int goal, int[] out) {
        int len = rec[3 * goal + 1];
        if (len > out.length) {
            return len;
        }
        int i = 0;
        for (int c = goal; c != start; c = rec[3 * c + 2]) {
            out[i++] = c;
        }
        return len;
    }

    private int nextId() {
        if (++searchId >= Integer.MAX_VALUE / 2) {
            java.util.Arrays.fill(rec, 0);
            searchId = 1;
        }
        return searchId;
    }

    /** Ties on f go to the smaller h: the key packs f above h. */
    private void push(int f, int hv, int cell) {
        open.push(((long) f << 32) | (hv & 0xffffffffL), cell);
    }
}
