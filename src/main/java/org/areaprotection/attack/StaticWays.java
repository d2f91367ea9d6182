package org.areaprotection.attack;

import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;

/**
 * Per attacker, the shortest way on the static map that its target's distance field gives (from each
 * cell the neighbour one step nearer, the lowest-numbered on ties), remembered between looks. That way
 * depends only on the cell it starts from, so the way from any cell on a remembered way is that way's
 * rest: a look from a cell already on it walks nothing, and a look from elsewhere walks only until it
 * joins the remembered way (often a few cells: the attackers move along shortest ways too) and splices
 * the new part in front. Buffers grow per attacker to its longest way (no allocation per look once
 * grown). Not thread-safe.
 */
final class StaticWays {
    private final GridMap map;
    /** attacker -> cells of its way by distance to the target: way[a][d] is the way's cell at distance d (way[a][0] the target). */
    private final int[][] way;
    /** attacker -> the way's length (distance of its first cell), -1 when nothing is remembered. */
    private final int[] length;
    private final int[] nb = new int[4];

    /** Buffers for {@code attackers} attackers on {@code map}. */
    StaticWays(GridMap map, int attackers) {
        if (attackers < 0) {
            throw new IllegalArgumentException("attackers must be >= 0: " + attackers);
        }
        this.map = map;
        way = new int[attackers][];
        length = new int[attackers];
        java.util.Arrays.fill(length, -1);
    }

    /**
     * Brings attacker a's remembered way up to date for a way from {@code from} to the goal of
     * {@code field} ({@code target}, at distance 0) and returns its length, the distance of {@code from}
     * ({@code Integer.MAX_VALUE} where the goal is out of reach: then nothing is remembered). The way's
     * cells, the goal included and {@code from} not, are then {@link #cell cell(a, d)} for d in
     * [0, length). O(cells walked before joining the remembered way).
     */
    int wayFrom(int a, int from, int target, DistanceField field) {
        int dist = field.at(from);
        if (dist == Integer.MAX_VALUE) {
            return dist;
        }
        int[] cells = way[a];
        if (length[a] < 0 || cells[0] != target) {
            length[a] = 0; // nothing remembered for this target: start from the target itself
            cells = ensure(a, 1);
            cells[0] = target;
        }
        if (dist <= length[a] && cells[dist] == from) {
            return dist; // on the remembered way: its rest is the way from here
        }
        cells = ensure(a, dist + 1);
        // walk from `from` until a cell of the remembered way (the target at the latest), overwriting the
        // entries above it: they led into the part that is replaced
        int c = from;
        int d = dist;
        int known = length[a];
        while (d > known || cells[d] != c) {
            cells[d] = c;
            int k = map.neighbours(c, nb);
            int next = -1;
            for (int i = 0; i < k; i++) {
                if (field.at(nb[i]) == d - 1 && (next < 0 || nb[i] < next)) {
                    next = nb[i];
                }
            }
            c = next;
            d--;
        }
        length[a] = dist;
        return dist;
    }

    /** The cell at distance {@code d} on attacker a's way after {@link #wayFrom} (d = 0: the target). */
    int cell(int a, int d) {
        return way[a][d];
    }

    private int[] ensure(int a, int size) {
        int[] cells = way[a];
        if (cells == null || cells.length < size) {
            int[] grown = new int[Math.max(size, cells == null ? 16 : 2 * cells.length)];
            if (cells != null && length[a] >= 0) {
                System.arraycopy(cells, 0, grown, 0, length[a] + 1);
            }
            way[a] = grown;
            cells = grown;
        }
        return cells;
    }
}
