package org.areaprotection.move;

import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;

/**
 * The sides that the run's failed searches closed off, shared by every agent of both teams: a failure's
 * certificate ({@link AStar#failureCertificate}) with the cells of its side ({@link AStar#failureRegion}).
 *
 * <p>Why it is exact: every neighbour of a region cell outside the region is a static wall or a cell of
 * its wall. While each wall cell is blocked for the agent asking, no path of that agent crosses the
 * region's border, so a search between a cell inside and a cell outside fails, whoever searches and
 * wherever the agents inside or outside have gone. The per-agent certificates of {@link BlockedComponents}
 * need the same start and goal; a region also answers another agent, or the same agent from another cell
 * of the region, e.g. the next attacker of a queue shut out at a door held by a defender, or a team-mate
 * of the one whose local repair marked the agent standing in the door.
 *
 * <p>At most {@link #SLOTS} regions are kept, the oldest replaced first; a cell's regions are the bits of
 * one int per cell (its top bit the visits of {@link #closedAgain}), borrowed from the mover's pooled
 * arrays and cleared again by {@link #release}. Cost:
 * recording O(region + wall), asking O(1) plus the wall of each region holding exactly one of the two
 * cells.
 */
final class FailedRegions {
    static final int SLOTS = 31;
    private final MoverCells scratch;
    private final GridMap map;
    private final int cells;
    private int[] bits; // cell -> the slots whose region holds it; null until the first region
    private final int[][] region = new int[SLOTS][];
    private final int[] regionLen = new int[SLOTS];
    private final int[][] wall = new int[SLOTS][];
    private final int[] wallLen = new int[SLOTS];
    private final long[] work = new long[SLOTS];
    private int live; // bit per slot in use
    private final int[] regionBuffer = new int[AStar.MAX_REGION];

    FailedRegions(MoverCells scratch, GridMap map) {
        this.scratch = scratch;
        this.map = map;
        this.cells = map.cells();
    }

    private long records; // regions recorded by this run; record n is kept in slot n % SLOTS until n + SLOTS

    /**
     * Keeps the region of the search that has just failed (if it has one), with the work it cost: its
     * certificate, {@code certificate[0..w)} as {@link AStar#failureCertificate} gave it, is the wall.
     *
     * @return the region's ticket for {@link #closedAgain}, or -1 when the search left no region
     */
    long record(int[] certificate, int w, AStar astar, long cost) {
        int r = astar.failureRegion(regionBuffer);
        if (r < 0) {
            return -1;
        }
        if (bits == null) {
            bits = scratch.regionBits(cells);
        }
        long ticket = records++;
        int slot = (int) (ticket % SLOTS);
        clear(slot);
        int[] rc = grown(region[slot], r);
        region[slot] = rc;
        System.arraycopy(regionBuffer, 0, rc, 0, r);
        regionLen[slot] = r;
        int[] wc = grown(wall[slot], w);
        wall[slot] = wc;
        System.arraycopy(certificate, 0, wc, 0, w);
        wallLen[slot] = w;
        work[slot] = cost;
        int bit = 1 << slot;
        for (int i = 0; i < r; i++) {
            bits[rc[i]] |= bit;
        }
        live |= bit;
        return ticket;
    }

    private static int[] grown(int[] a, int n) {
        return a != null && a.length >= n ? a : new int[Math.max(16, Integer.highestOneBit(Math.max(1, n)) * 2)];
    }

    private void clear(int slot) {
        int bit = 1 << slot;
        if ((live & bit) == 0) {
            return;
        }
        int[] rc = region[slot];
        for (int i = regionLen[slot] - 1; i >= 0; i--) {
            bits[rc[i]] &= ~bit;
        }
        live &= ~bit;
    }

    /**
     * The work of the search that recorded a region telling that a search from {@code start} to
     * {@code goal} with {@code closed} cells blocked fails now (one of the two cells in the region, the
     * other not, its whole wall closed), or -1 when no region tells it.
     */
    long failing(int start, int goal, Components.Closed closed) {
        if (live == 0) {
            return -1;
        }
        int candidates = (bits[start] ^ bits[goal]) & live;
        while (candidates != 0) {
            int slot = Integer.numberOfTrailingZeros(candidates);
            candidates &= candidates - 1;
            if (walled(slot, start, closed)) {
                return work[slot];
            }
        }
        return -1;
    }

    private boolean walled(int slot, int start, Components.Closed closed) {
        int[] wc = wall[slot];
        for (int i = wallLen[slot] - 1; i >= 0; i--) {
            int c = wc[i];
            if (c == start || !closed.closed(c)) {
                return false; // the start is never blocked for its own search
            }
        }
        return true;
    }

    /**
     * The most cells {@link #closedAgain} visits: enough for a wall that opened where the agent who left
     * stepped into the crowd behind it, cheap beside the search it replaces when the way is open.
     */
    static final int REOPENED_BUDGET = 16;
    /** The bit above the slots' marks a cell {@link #closedAgain} has visited; cleared before it returns. */
    private static final int VISITED = 1 << SLOTS;
    private final int[] visited = new int[REOPENED_BUDGET];
    private final int[] visitNeighbours = new int[4];

    /**
     * Whether the region recorded under {@code ticket} (by {@link #record}; false once it has been
     * replaced) still shows that a search from {@code start} to {@code goal} with {@code closed} cells
     * blocked fails, although some of its wall has opened: one of the two cells is inside the region, the
     * other (the target) outside, and a breadth-first search from the open wall cells over open cells
     * outside the region is exhausted within {@link #REOPENED_BUDGET} cells without meeting the target.
     *
     * <p>Why it is exact: every neighbour of a region cell outside the region is a static wall or a wall
     * cell. A path from start to goal crosses the region's border, and where it last leaves the region
     * (start inside) or first enters it (goal inside) it steps on an open wall cell, from which the rest of
     * the path (or the part before, reversed) reaches the target without entering the region. No such
     * cell reaching the target means no path. It answers the agent who fails again and again from the same
     * cell as a crowd outside its side shuffles (a cell of its wall left, the one behind still taken),
     * which voids its certificate each phase. O(wall + budget); allocates nothing.
     */
    boolean closedAgain(long ticket, int start, int goal, Components.Closed closed) {
        if (ticket < 0 || ticket < records - SLOTS) {
            return false;
        }
        int slot = (int) (ticket % SLOTS);
        int bit = 1 << slot;
        boolean startInside = (bits[start] & bit) != 0;
        if (startInside == ((bits[goal] & bit) != 0)) {
            return false;
        }
        int target = startInside ? goal : start;
        int[] wc = wall[slot];
        int[] q = visited;
        int t = 0;
        boolean closedOff = true;
        for (int i = wallLen[slot] - 1; i >= 0 && closedOff; i--) {
            int c = wc[i];
            if (c == target || c == start) {
                closedOff = false; // the start is never blocked for its own search
            } else if ((bits[c] & VISITED) == 0 && !closed.closed(c)) {
                if (t == REOPENED_BUDGET) {
                    closedOff = false;
                } else {
                    bits[c] |= VISITED;
                    q[t++] = c;
                }
            }
        }
        for (int h = 0; closedOff && h < t; h++) {
            int k = map.neighbours(q[h], visitNeighbours);
            for (int i = 0; i < k && closedOff; i++) {
                int n = visitNeighbours[i];
                int b = bits[n];
                if ((b & (VISITED | bit)) != 0) {
                    continue; // visited, or inside the region
                }
                if (n == target) {
                    closedOff = false;
                } else if (!closed.closed(n)) {
                    if (t == REOPENED_BUDGET) {
                        closedOff = false; // too far to tell: let the search decide
                    } else {
                        bits[n] = b | VISITED;
                        q[t++] = n;
                    }
                }
            }
        }
        for (int i = 0; i < t; i++) {
            bits[q[i]] &= ~VISITED;
        }
        return closedOff;
    }

    /** Clears this run's regions from the pooled bits. O(the regions kept). */
    void release() {
        for (int slot = 0; slot < SLOTS; slot++) {
            clear(slot);
        }
    }
}
