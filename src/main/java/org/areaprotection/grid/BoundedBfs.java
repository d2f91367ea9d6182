package org.areaprotection.grid;

import java.util.Arrays;

/**
 * Distances from one cell to a small set of member cells (the free defenders, say) by a BFS over the
 * passable cells that stops early: once enough members are met (after the whole layer of the last one,
 * so ties at that distance are all seen) or past a radius. Its per-cell buffers are allocated once and
 * reused for every search and every member set, with stamps instead of clearing; each search costs only
 * what it visits.
 *
 * <p>Not thread-safe; one instance per caller and map.
 */
public final class BoundedBfs {
    private final GridMap map;
    private final int[] memberIndex; // cell -> member index, or -1
    private final int[] mark;
    private final int[] dist;
    private final int[] queue;
    private final int[] nb = new int[4];
    private int[] members = new int[0];
    private int memberCount;
    private int stamp;
    private boolean capped;

    public BoundedBfs(GridMap map) {
        this.map = map;
        int cells = map.cells();
        memberIndex = new int[cells];
        Arrays.fill(memberIndex, -1);
        mark = new int[cells];
        dist = new int[cells];
        queue = new int[cells];
    }

    /**
     * Makes {@code cells[0..count)} the member set (distinct cells of the map), member j being
     * {@code cells[j]}; replaces the previous set. O(previous + count).
     *
     * @throws IllegalArgumentException if a cell is off the map or given twice
     */
    public void members(int[] cells, int count) {
        for (int j = 0; j < memberCount; j++) {
            memberIndex[members[j]] = -1;
        }
        if (members.length < count) {
            members = new int[Math.max(count, 2 * members.length)];
        }
        memberCount = 0;
        for (int j = 0; j < count; j++) {
            int c = cells[j];
            if (c < 0 || c >= memberIndex.length || memberIndex[c] >= 0) {
                members(cells, 0);
                throw new IllegalArgumentException("member " + j + ": cell " + c + " is off the map or repeated");
            }
            memberIndex[c] = j;
            members[memberCount++] = c;
        }
    }

    /** Number of members. */
    public int memberCount() {
        return memberCount;
    }

    /**
     * Writes into {@code out[j]} the distance from {@code start} to member j for every member met; the
     * others are left as they are. The search stops after the layer in which the {@code need}-th member
     * is met, and expands no cell at distance {@code radius}. The start counts as at distance 0 even if
     * blocked. O(cells visited).
     *
     * @return the number of members met; 0 when {@code radius < 0}
     * @see #capped()
     */
    public int distances(int start, int radius, int need, int[] out) {
        capped = radius < 0 && need > 0;
        if (radius < 0) {
            return 0;
        }
        if (++stamp == Integer.MAX_VALUE) {
            Arrays.fill(mark, 0);
            stamp = 1;
        }
        int met = 0;
        int limit = Integer.MAX_VALUE;
        int tail = 0;
        mark[start] = stamp;
        dist[start] = 0;
        queue[tail++] = start;
        for (int head = 0; head < tail; head++) {
            int c = queue[head];
            int d = dist[c];
            if (d > limit) {
                break;
            }
            int j = memberIndex[c];
            if (j >= 0) {
                out[j] = d;
                if (++met == need) {
                    limit = d;
                }
            }
            if (d == radius || d == limit) {
                capped |= d == radius && d != limit;
                continue; // nothing farther is needed
            }
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int v = nb[i];
                if (mark[v] != stamp) {
                    mark[v] = stamp;
                    dist[v] = d + 1;
                    queue[tail++] = v;
                }
            }
        }
        capped &= met < need;
        return met;
    }

    /**
     * Whether the last {@link #distances} search was cut short by its radius: it met fewer members than it
     * needed and reached cells at the radius, so members farther away may exist. False means it met every
     * member it could (the start's component holds no other within any radius). True after a search with
     * a negative radius that needed a member. O(1).
     */
    public boolean capped() {
        return capped;
    }
}
