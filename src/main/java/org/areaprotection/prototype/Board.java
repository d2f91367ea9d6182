package org.areaprotection.prototype;

import java.util.Arrays;

/**
 * The prototype's mutable world for one run: who stands where, which cells are (or ever were) some
 * agent's destination, and the map's one generator, {@code Random(1)}, that every neighbour list is
 * shuffled with. Agents are numbered as in the project: attackers 0..m-1, then defenders.
 *
 * <p>Also the prototype's BFS with its exact draws ({@link #bfsPath}), and the cheap equivalent for
 * searches whose order does not matter ({@link #drawBfs}).
 */
final class Board {
    static final int EMPTY = -1;

    final StaticGrid grid;
    final int attackers;
    final int[] occupant;
    private final int[] destinationMarks;
    final JavaRandom mapRandom = new JavaRandom(1);
    private final int[] nb = new int[4];
    // exact BFS scratch
    private final int[] seen;
    private final int[] prev;
    private final int[] queue;
    private int stamp;
    /** BFS runs that had to be replayed draw by draw because a skip would not have been exact. */
    long exactReplays;

    /** False replays every BFS draw by draw (for tests: skipping must not change anything). */
    private final boolean skipping;

    Board(StaticGrid grid, int attackers, int[] cells, boolean skipping) {
        this.grid = grid;
        this.skipping = skipping;
        this.attackers = attackers;
        this.occupant = new int[grid.cells];
        Arrays.fill(occupant, EMPTY);
        for (int a = 0; a < cells.length; a++) {
            occupant[cells[a]] = a;
        }
        this.destinationMarks = new int[grid.cells];
        this.seen = new int[grid.cells];
        this.prev = new int[grid.cells];
        this.queue = new int[grid.cells + 1];
    }

    boolean isDestination(int cell) {
        return destinationMarks[cell] > 0;
    }

    /** The prototype never unmarks a destination. */
    void markDestination(int cell) {
        destinationMarks[cell]++;
    }

    boolean sameTeam(int a, int b) {
        return (a < attackers) == (b < attackers);
    }

    /**
     * The prototype's {@code Map.neighbors(cell, onlyEmpty, false)}: passable 4-neighbours in the order
     * up, left, right, down (only unoccupied ones if asked), then shuffled by the map's generator.
     */
    int neighbours(int cell, boolean onlyEmpty, int[] out) {
        int k = grid.neighbours(cell, out);
        if (onlyEmpty) {
            int j = 0;
            for (int i = 0; i < k; i++) {
                if (occupant[out[i]] == EMPTY) {
                    out[j++] = out[i];
                }
            }
            k = j;
        }
        mapRandom.shuffle(out, k);
        return k;
    }

    /**
     * Advances the map's generator exactly as a prototype BFS over the whole component of
     * {@code source} would (the distance version; its result does not depend on the order). Skips by
     * count when that is exact, else replays the BFS draw by draw.
     */
    void drawBfs(int source) {
        long draws = grid.bfsDraws(source);
        if (skipping && LcgIndex.clean(mapRandom.state(), draws)) {
            mapRandom.skip(draws);
        } else {
            exactReplays++;
            bfsPath(source, -1, null, null);
        }
    }

    /**
     * The prototype's {@code BFS.findPath} / {@code findPathWithout} with its draws: the path from
     * {@code source} to {@code target} (first step first, target last, source excluded), written to
     * {@code out} and its length returned; 0 when the target is not reached. {@code target == source}
     * returns at once with the one-cell path, without drawing, as the prototype does.
     *
     * @param target    the goal, or -1 for a search that only fills the tree
     * @param forbidden cells not entered (counted per cell, any positive count forbids), or null
     * @param out       receives the path; at least as long as the path, or null when target is -1
     */
    int bfsPath(int source, int target, int[] forbidden, int[] out) {
        return bfsPath(source, target, forbidden, out, null);
    }

    /**
     * As {@link #bfsPath(int, int, int[], int[])}; with {@code components} (of the same forbidden set)
     * the search stops once the target is found and skips the rest of its draws by count, when exact.
     */
    int bfsPath(int source, int target, int[] forbidden, int[] out, ForbiddenComponents components) {
        if (target == source) {
            out[0] = target;
            return 1;
        }
        long drawn = 0;
        long total = skipping && components != null && target >= 0 ? components.bfsDraws(source) : -1;
        startSearch(source);
        int head = 0;
        int tail = 1;
        while (head < tail) {
            int c = queue[head++];
            int k = neighbours(c, false, nb);
            drawn += JavaRandom.shuffleDraws(k);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (seen[n] != stamp && (forbidden == null || forbidden[n] == 0)) {
                    seen[n] = stamp;
                    prev[n] = c;
                    queue[tail++] = n;
                }
            }
            if (total >= 0 && seen[target] == stamp && LcgIndex.clean(mapRandom.state(), total - drawn)) {
                // the path is fixed now; the rest of the search only draws
                mapRandom.skip(total - drawn);
                break;
            }
        }
        if (target < 0 || seen[target] != stamp) {
            return 0;
        }
        int len = 0;
        for (int c = target; c != source; c = prev[c]) {
            len++;
        }
        int i = len;
        for (int c = target; c != source; c = prev[c]) {
            out[--i] = c;
        }
        return len;
    }

    /** Starts a breadth-first search: a new stamp (clearing the marks when it wraps), the queue holding {@code source} alone. */
    private void startSearch(int source) {
        if (++stamp == 0) {
            Arrays.fill(seen, 0);
            stamp = 1;
        }
        queue[0] = source;
        seen[source] = stamp;
    }

    /**
     * The length of the path {@link #bfsPath} would return (1 when source is target, 0 when the target
     * cannot be reached avoiding the forbidden cells), with its draws, without its order: the length
     * is a distance, so only the draws are counted, replayed one by one where a skip would not be exact.
     */
    int bfsLength(int source, int target, int[] forbidden, ForbiddenComponents components, int[] scratch) {
        if (target == source) {
            return 1;
        }
        long draws = components.bfsDraws(source);
        if (!skipping || !LcgIndex.clean(mapRandom.state(), draws)) {
            exactReplays++;
            return bfsPath(source, target, forbidden, scratch);
        }
        mapRandom.skip(draws);
        if (!components.reaches(source, target)) {
            return 0;
        }
        startSearch(source);
        int head = 0;
        int tail = 1;
        prev[source] = 0; // distance
        while (head < tail) {
            int c = queue[head++];
            int k = grid.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int n = nb[i];
                if (seen[n] != stamp && forbidden[n] == 0) {
                    seen[n] = stamp;
                    prev[n] = prev[c] + 1;
                    if (n == target) {
                        return prev[n];
                    }
                    queue[tail++] = n;
                }
            }
        }
        throw new IllegalStateException("components say reachable, BFS disagrees");
    }

    /**
     * The prototype's {@code BFS.minPathLength(source, target)}: the shortest distance, but 1 when
     * source is target and 0 when target cannot be reached (both as the prototype returns them), with
     * the draws of that search.
     */
    int minPathLength(int source, int target) {
        if (source == target) {
            return 1;
        }
        drawBfs(source);
        if (!grid.connected(source, target)) {
            return 0;
        }
        return grid.field(target)[source];
    }
}
