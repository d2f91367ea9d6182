package org.areaprotection.strategy;

import java.util.Arrays;
import java.util.List;
import java.util.stream.IntStream;
import org.areaprotection.grid.BoundedBfs;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.GridMap;

/**
 * Steps 3 and 4 of {@link CutPlanner}: manning the cut (defenders keep cut cells they are bound for,
 * the others are matched by {@link BottleneckMatching}) and placing the remaining defenders on targets,
 * the closest (defender, cell) pair first. Distances come from one {@link BoundedBfs} reused by every
 * plan on the map, on large maps bounded by a doubling radius (the same decisions). Not thread-safe.
 */
final class CutManning {
    /*
     * On maps of at most this many cells, distances from a cut cell or target come from the map's cached
     * field of that cell (an array load per defender) instead of a BFS per plan: the cells a run plans for
     * recur from plan to plan and seed to seed, and a field costs one such BFS once. On larger maps a
     * field costs more than the bounded searches it would spare, and memory besides. Same distances.
     */
    private static final int FIELD_CELLS = 1 << 16;
    /*
     * Above this many cells visited by unbounded searches in all (searches x cells), distances are found
     * in rounds of doubling radius, stopping at the first round that provably decides as all distances
     * would (matchWithin, place): at 2,000 cut cells on a 2000 x 2000 map a search per cell to its
     * farthest defender costs 8 x 10^9 cell visits, one to the radius the matching needs a few per cent.
     */
    static final long ROUND_CELLS = 1L << 24;

    private final GridMap map;
    private final BoundedBfs bfs;
    private final boolean fields;
    /** Fields of the planner's own (multi-stage's, {@link OwnFields}), or null when it keeps none. */
    private final OwnFields own;
    /** Whether distances come from fields, whatever the radius (no search is ever cut short). */
    private final boolean exact;
    private final long roundCells;
    private int[] memberCells = new int[0];

    /** Where distances come from on maps of at most {@code FIELD_CELLS} cells; larger maps always search. */
    enum Distances {
        /** the map's cached fields (min-cut: the cells recur from seed to seed) */
        MAP_FIELDS,
        /** fields of the planner's own, bounded in memory (multi-stage: it adds nothing to the map's cache) */
        OWN_FIELDS,
        /** bounded searches only (tests of the searches on small maps) */
        SEARCHES
    }

    /**
     * @param distances  where distances come from on small maps
     * @param roundCells cells of unbounded searches above which distances are found in rounds
     *                   ({@link #ROUND_CELLS}; tests pass 0 to take rounds on small maps too)
     */
    CutManning(GridMap map, Distances distances, long roundCells) {
        if (roundCells < 0) {
            throw new IllegalArgumentException("roundCells must not be negative, got " + roundCells);
        }
        this.map = map;
        this.bfs = new BoundedBfs(map);
        boolean small = map.cells() <= FIELD_CELLS;
        this.fields = distances == Distances.MAP_FIELDS && small;
        boolean ownFields = distances == Distances.OWN_FIELDS && small;
        this.own = ownFields ? new OwnFields(map) : null;
        this.exact = fields || ownFields;
        this.roundCells = roundCells;
    }

    /** Whether this planner keeps fields of its own ({@link Distances#OWN_FIELDS} on a small map), so may be lent some. */
    boolean keepsOwnFields() {
        return own != null;
    }

    /**
     * Lends exact distance fields the caller already holds for these cells (multi-stage's of its targets,
     * made for learning), read instead of fields of this planner's own: the same distances without a
     * second BFS per target. Only for a planner keeping fields of its own; the fields are kept, not copied.
     *
     * @throws IllegalArgumentException on arrays of different lengths, a cell off the map, a field of
     *                                  another size, or a planner that keeps no fields of its own
     */
    void lendFields(int[] cells, DistanceField[] fields) {
        if (own == null) {
            throw new IllegalArgumentException("this planner keeps no fields of its own");
        }
        own.lend(cells, fields);
    }

    /** Makes {@code cells} the members that {@link #distancesToMembers} measures to. */
    private void members(int[] cells) {
        bfs.members(cells, cells.length);
        memberCells = cells;
    }

    /** Keeps defenders already bound for a cut cell, then matches the others to the unmanned cells. */
    void man(CutPlanner.Situation s, int[] cut, int[] dA, boolean[] isTarget, int[] goals, boolean[] used,
            int[] keepOwner, List<String> notes) {
        int n = goals.length;
        int[] rows = new int[cut.length];
        int r = 0;
        for (int c : cut) {
            int d = keepOwner == null ? -1 : keepOwner[c];
            if (d >= 0) {
                goals[d] = c;
                used[c] = true;
                notes.add("defender " + d + " keeps cut cell " + map.format(c));
            } else {
                rows[r++] = c;
            }
        }
        rows = Arrays.copyOf(rows, r);
        int[] free = freeDefenders(goals);
        if (rows.length == 0 || free.length == 0) {
            for (int c : rows) {
                notes.add("cut cell " + map.format(c) + " unmanned: no defender left");
            }
            return;
        }
        members(cellsOf(s.defenders(), free));
        int[] deadline = new int[rows.length];
        for (int i = 0; i < rows.length; i++) {
            int c = rows[i];
            // in time: moves - headStart + margin < dA, so no need to look further than that
            long radius = isTarget[c] ? Integer.MAX_VALUE : (long) dA[c] + s.headStart() - s.margin() - 1;
            deadline[i] = (int) Math.max(-1, Math.min(Integer.MAX_VALUE, radius));
        }
        Matched timely = matchWithin(rows, deadline, free.length);
        int[][] dist = timely.cost();
        int[] match = timely.match();
        if (matched(match) < rows.length) {
            int[] unbounded = new int[rows.length];
            Arrays.fill(unbounded, Integer.MAX_VALUE);
            Matched any = matchWithin(rows, unbounded, free.length);
            if (matched(any.match()) > matched(match)) {
                notes.add("the defenders cannot man every cut cell in time: manning them as early as possible instead");
                match = any.match();
                dist = any.cost();
            }
        }
        for (int i = 0; i < rows.length; i++) {
            int c = rows[i];
            if (match[i] < 0) {
                notes.add("cut cell " + map.format(c) + " unmanned: no free defender can reach it");
                continue;
            }
            int d = free[match[i]];
            goals[d] = c;
            used[c] = true;
            int moves = dist[i][match[i]];
            notes.add("defender " + d + " at " + map.format(s.defenders()[d]) + " -> cut cell " + map.format(c)
                    + " (" + moves(moves) + "; nearest attacker " + moves(dA[c]) + " away)");
        }
    }

    /** Gives {@code cellsToTake} (in priority order) to free defenders: kept goals first, then the closest pair first. */
    void place(CutPlanner.Situation s, int[] cellsToTake, String what, int[] goals, boolean[] used, int[] keepOwner,
            List<String> notes) {
        int[] wanted = Arrays.stream(cellsToTake).filter(c -> !used[c]).toArray();
        if (keepOwner != null) {
            for (int c : wanted) {
                int d = keepOwner[c];
                if (d >= 0 && goals[d] < 0) {
                    goals[d] = c;
                    used[c] = true;
                    notes.add("defender " + d + " keeps " + what + " " + map.format(c));
                }
            }
            wanted = Arrays.stream(wanted).filter(c -> !used[c]).toArray();
        }
        int[] free = freeDefenders(goals);
        if (free.length == 0 || wanted.length == 0) {
            return;
        }
        long pairs = (long) free.length * wanted.length;
        if (pairs > 50_000_000L) {
            // too many pairs to sort: defenders in index order take the first cells in priority order
            for (int i = 0; i < Math.min(free.length, wanted.length); i++) {
                goals[free[i]] = wanted[i];
                used[wanted[i]] = true;
                notes.add("defender " + free[i] + " -> " + what + " " + map.format(wanted[i]));
            }
            return;
        }
        boolean[] defenderTaken = new boolean[free.length];
        int left = Math.min(free.length, wanted.length);
        // the closest pairs first: in rounds of doubling radius, each round taking every pair within its
        // radius in that order (the pairs of earlier rounds are all taken or blocked), the last one all
        // pairs left, unreachable ones too; on small maps one round of all pairs
        for (int radius = firstRadius(left, Math.max(free.length, wanted.length)); left > 0; radius = doubled(radius)) {
            long[] keyed = pairsWithin(s, wanted, used, free, defenderTaken, radius);
            Arrays.sort(keyed);
            for (long key : keyed) {
                if (left == 0) {
                    break;
                }
                int pair = (int) key;
                int i = pair / free.length;
                int j = pair % free.length;
                int c = wanted[i];
                if (used[c] || defenderTaken[j]) {
                    continue;
                }
                int dd = (int) (key >>> 32);
                used[c] = true;
                defenderTaken[j] = true;
                goals[free[j]] = c;
                left--;
                notes.add("defender " + free[j] + " at " + map.format(s.defenders()[free[j]]) + " -> " + what + " "
                        + map.format(c) + (dd == BottleneckMatching.NONE ? " (unreachable)" : " (" + moves(dd) + ")"));
            }
        }
    }

    /**
     * Sort keys {@code distance << 32 | i * free.length + j} of the pairs of a wanted cell i not yet used
     * and a free defender j not yet taken that are at most {@code radius} apart; when no search was cut
     * short by the radius, of all such pairs, unreachable ones at {@link BottleneckMatching#NONE}. One
     * search per cell on the shorter side (from the wanted cells when their fields are read), each
     * stopping once it has found the whole other side or at the radius.
     */
    private long[] pairsWithin(CutPlanner.Situation s, int[] wanted, boolean[] used, int[] free, boolean[] defenderTaken,
            int radius) {
        int[] rows = IntStream.range(0, wanted.length).filter(i -> !used[wanted[i]]).toArray();
        int[] cols = IntStream.range(0, free.length).filter(j -> !defenderTaken[j]).toArray();
        boolean fromWanted = exact || rows.length <= cols.length;
        int[] from = fromWanted ? rows : cols;
        int[] to = fromWanted ? cols : rows;
        int[] toCells = new int[to.length];
        for (int k = 0; k < to.length; k++) {
            toCells[k] = fromWanted ? s.defenders()[free[to[k]]] : wanted[to[k]];
        }
        members(toCells);
        int[][] d = new int[from.length][];
        boolean complete = true;
        long within = 0;
        for (int k = 0; k < from.length; k++) {
            d[k] = distancesToMembers(fromWanted ? wanted[from[k]] : s.defenders()[free[from[k]]], radius);
            complete &= !searchCapped();
            for (int v : d[k]) {
                within += v != BottleneckMatching.NONE ? 1 : 0;
            }
        }
        long[] keyed = new long[complete ? from.length * to.length : (int) within];
        int n = 0;
        for (int k = 0; k < from.length; k++) {
            for (int l = 0; l < to.length; l++) {
                int dist = d[k][l];
                if (complete || dist != BottleneckMatching.NONE) {
                    int i = fromWanted ? from[k] : to[l];
                    int j = fromWanted ? to[l] : from[k];
                    keyed[n++] = ((long) dist << 32) | ((long) i * free.length + j);
                }
            }
        }
        return keyed;
    }

    /**
     * The bottleneck matching of {@code rows} to the members over the pairs at most {@code limit[i]} apart
     * for row i, as {@link BottleneckMatching#assign} gives it with every such distance known, and the
     * distances it was found with. On small maps every row's distances are found at once; on large ones in
     * rounds of doubling radius, stopping at the first round whose matching matches min(rows, members)
     * (or in which every row is exact): that round's costs hold every pair at most its radius apart, its
     * bottleneck is within the radius, and the assignment reads only pairs up to the bottleneck, so the
     * matching is the one all distances give.
     */
    private Matched matchWithin(int[] rows, int[] limit, int members) {
        int[][] cost = new int[rows.length][];
        boolean[] exact = new boolean[rows.length]; // every pair of the row within its limit is known
        for (int radius = firstRadius(rows.length, members);; radius = doubled(radius)) {
            boolean all = true;
            for (int i = 0; i < rows.length; i++) {
                if (!exact[i]) {
                    int r = Math.min(limit[i], radius);
                    cost[i] = distancesToMembers(rows[i], r);
                    exact[i] = r == limit[i] || !searchCapped();
                    all &= exact[i];
                }
            }
            int[] match = BottleneckMatching.assign(cost, members);
            if (all || matched(match) == Math.min(rows.length, members)) {
                return new Matched(cost, match);
            }
        }
    }

    /** A matching and the costs it was found with ({@code cost[row][member]}). */
    private record Matched(int[][] cost, int[] match) {
    }

    /**
     * The first radius of the doubling rounds for {@code searches} searches towards {@code members} cells:
     * unbounded (one round) while those searches would visit at most {@code roundCells} cells in all;
     * else about the distance between members spread evenly over the map.
     */
    private int firstRadius(int searches, int members) {
        if (exact || (long) searches * map.cells() <= roundCells) {
            return Integer.MAX_VALUE;
        }
        return (int) Math.max(1, Math.ceil(Math.sqrt((double) map.cells() / Math.max(1, members))));
    }

    private static int doubled(int radius) {
        return radius > Integer.MAX_VALUE / 2 ? Integer.MAX_VALUE : 2 * radius;
    }

    /** Whether the last {@link #distancesToMembers} was cut short by its radius (never for a field). */
    private boolean searchCapped() {
        return !exact && bfs.capped();
    }

    private static String moves(int n) {
        return n == 1 ? "1 move" : n + " moves";
    }

    static int[] freeDefenders(int[] goals) {
        int n = 0;
        for (int g : goals) {
            if (g < 0) {
                n++;
            }
        }
        int[] free = new int[n];
        for (int d = 0, i = 0; d < goals.length; d++) {
            if (goals[d] < 0) {
                free[i++] = d;
            }
        }
        return free;
    }

    private static int matched(int[] match) {
        int n = 0;
        for (int m : match) {
            if (m >= 0) {
                n++;
            }
        }
        return n;
    }

    /** Distance to each member of the BFS's set, {@link BottleneckMatching#NONE} when farther than {@code radius} or unreachable. */
    private int[] distancesToMembers(int start, int radius) {
        int[] out = new int[bfs.memberCount()];
        if (fields) {
            readWithin(map.distances().field(start), memberCells, radius, out);
            return out;
        }
        if (own != null) {
            own.distances(start, memberCells, radius, out);
            return out;
        }
        Arrays.fill(out, BottleneckMatching.NONE);
        bfs.distances(start, radius, out.length, out);
        return out;
    }

    /**
     * Writes into {@code out[j]} the distance {@code f} gives for {@code members[j]} when it is at most
     * {@code radius} (none when {@code radius} is negative), else {@link BottleneckMatching#NONE}: how the
     * manning reads a whole field, the map's or a planner's own.
     */
    static void readWithin(DistanceField f, int[] members, int radius, int[] out) {
        for (int j = 0; j < out.length; j++) {
            out[j] = within(f.at(members[j]), radius);
        }
    }

    /** {@code d} when at most {@code radius} (none when it is negative), else {@link BottleneckMatching#NONE}. */
    static int within(int d, int radius) {
        return radius >= 0 && d <= radius ? d : BottleneckMatching.NONE;
    }

    private static int[] cellsOf(int[] cellOf, int[] pick) {
        int[] out = new int[pick.length];
        for (int j = 0; j < pick.length; j++) {
            out[j] = cellOf[pick[j]];
        }
        return out;
    }
}
