package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;

/**
 * The prototype's SIM ({@code PathFreqStrategy(false, false, NONE, true, false)} at 9fd796d), once,
 * after the attackers' first move.
 *
 * <p>Repeatedly: estimate every attacker's path (the i-th attacker in list order is assumed to head for
 * the i-th target in file order; BFS paths avoiding the forbidden cells, with the BFS's draws); count
 * how many paths use each cell; take the most used cell not taken before, ties broken by the smallest
 * BFS distance to the defenders' centre cell and then by the prototype's hash-map order; find a
 * {@link SquareBottleneck} around it (none: stop); forbid its cells and estimate again; if no path got
 * longer the bottleneck is false and its cells are allowed again (every occurrence, as the prototype's
 * {@code removeAll} does), else each of its cells goes to the free defender nearest by BFS (sorted with
 * the JDK's sort and the prototype's quirky distance: 0 when unreachable, 1 on the cell itself). Stop
 * when no cell is left or no defender is free; defenders left over get RND's allocation from a fresh
 * {@code Random(10)}.
 *
 * <p>The hash-map order is not reproducible (identity hash codes): this class takes the tied cell that
 * the paths reached first, or the one a {@link TieBreak} names, and counts the decisions that had a tie.
 */
final class PathFrequency {
    /**
     * Chooses among tied most-used cells: {@code tie} counts the tied decisions of the run from 0,
     * {@code candidates} are in first-reached order; returns an index into them.
     */
    interface TieBreak {
        int choose(int tie, int[] candidates);
    }

    static final TieBreak FIRST_REACHED = (tie, candidates) -> 0;

    private final Match m;
    private final Board board;
    private final GridMap map;
    private final TieBreak tieBreak;
    private final int[] forbidden;
    private final int[][] paths;
    private final int[] pathLength;
    private final int[] scratch;
    private final ForbiddenComponents components;
    private final int[] freq;
    private final int[] centreDistance;
    private final int[] freqStamp;
    private int stamp;
    private final List<Integer> reached = new ArrayList<>();
    private final boolean[] chosenBefore;
    /** Decisions whose most-used cell was tied, so that the prototype's own choice depended on its hash order. */
    int tiedDecisions;
    int decisions;

    private PathFrequency(Match m, TieBreak tieBreak) {
        this.m = m;
        this.board = m.board;
        this.map = board.grid.map;
        this.tieBreak = tieBreak;
        int cells = map.cells();
        this.forbidden = new int[cells];
        this.paths = new int[m.attackers][16];
        this.scratch = new int[cells];
        this.components = new ForbiddenComponents(board.grid);
        this.pathLength = new int[m.attackers];
        this.freq = new int[cells];
        this.centreDistance = new int[cells];
        this.freqStamp = new int[cells];
        this.chosenBefore = new boolean[cells];
    }

    static List<String> allocate(Match m) {
        return new PathFrequency(m, m.tieBreak).run();
    }

    private List<String> run() {
        List<String> lines = new ArrayList<>();
        List<Integer> free = new ArrayList<>();
        for (int d : m.defenderOrder) {
            if (!m.atGoal(d)) {
                free.add(d);
            }
        }
        int centre = centre();
        SquareBottleneck squares = new SquareBottleneck(map);
        int w = map.width();
        int used = 0;
        while (!free.isEmpty()) {
            estimate();
            int[] before = pathLength.clone();
            int best = mostUsed(centre);
            if (best < 0) {
                break;
            }
            chosenBefore[best] = true;
            int[] neck = squares.find(best);
            if (neck == null) {
                lines.add("no bottleneck around " + map.format(best) + ": stop");
                break;
            }
            for (int c : neck) {
                forbidden[c]++;
            }
            if (sameLengths(before)) {
                for (int c : neck) {
                    forbidden[c] = 0;
                }
                continue;
            }
            used++;
            StringBuilder held = new StringBuilder();
            for (int c : neck) {
                if (free.isEmpty()) {
                    break;
                }
                Integer[] order = free.toArray(new Integer[0]);
                Arrays.sort(order, (p, q) -> Integer.compare(board.minPathLength(m.cell[p], c), board.minPathLength(m.cell[q], c)));
                free = new ArrayList<>(Arrays.asList(order));
                int d = free.remove(0);
                m.setGoal(d, c);
                held.append(' ').append(map.format(c)).append(map.isPassable(c) ? "" : "(obstacle)");
            }
            lines.add("bottleneck " + used + " around " + map.format(best) + ", held at" + held);
        }
        if (!free.isEmpty()) {
            SimpleAllocations.random(m, new JavaRandom(10));
            lines.add(free.size() + " defender(s) left over take RND targets (Random(10))");
        }
        lines.add(0, "prototype SIM: " + decisions + " most-used cell decision(s), " + tiedDecisions
                + " of them tied (the prototype broke those ties by its hash-map order; here the cell reached first)");
        return lines;
    }

    /** The defenders' centre cell: integer means of their start rows and columns. */
    private int centre() {
        int w = map.width();
        long rows = 0;
        long cols = 0;
        int n = m.defenders();
        for (int d = 0; d < n; d++) {
            int c = m.instance.defenderStart(d);
            rows += c / w;
            cols += c % w;
        }
        return (int) (rows / n) * w + (int) (cols / n);
    }

    /**
     * The prototype's second estimate, which only compares path lengths: the lengths with their draws,
     * without the paths. True when no length changed (a false bottleneck).
     */
    private boolean sameLengths(int[] before) {
        components.update(forbidden);
        boolean same = true;
        for (int i = 0; i < m.attackers; i++) {
            int a = m.attackerOrder[i];
            same &= board.bfsLength(m.cell[a], m.instance.attackerTarget(i), forbidden, components, scratch) == before[i];
        }
        return same;
    }

    private void estimate() {
        components.update(forbidden);
        for (int i = 0; i < m.attackers; i++) {
            int a = m.attackerOrder[i];
            int len = board.bfsPath(m.cell[a], m.instance.attackerTarget(i), forbidden, scratch, components);
            if (paths[i].length < len) {
                paths[i] = new int[Math.max(len, 2 * paths[i].length)];
            }
            System.arraycopy(scratch, 0, paths[i], 0, len);
            pathLength[i] = len;
        }
    }

    /** The prototype's most frequent cell, or -1; draws the centre BFS as the prototype does. */
    private int mostUsed(int centre) {
        board.drawBfs(centre);
        int[] dist = board.grid.field(centre);
        if (++stamp == 0) {
            Arrays.fill(freqStamp, 0);
            stamp = 1;
        }
        reached.clear();
        for (int i = 0; i < m.attackers; i++) {
            for (int k = 0; k < pathLength[i]; k++) {
                int c = paths[i][k];
                if (freqStamp[c] != stamp) {
                    freqStamp[c] = stamp;
                    freq[c] = 1;
                    centreDistance[c] = dist[c];
                    reached.add(c);
                } else {
                    freq[c]++;
                }
            }
        }
        int maxF = 0;
        int minD = Integer.MAX_VALUE;
        for (int c : reached) {
            if (chosenBefore[c]) {
                continue;
            }
            if (freq[c] > maxF || (freq[c] == maxF && centreDistance[c] < minD)) {
                maxF = freq[c];
                minD = centreDistance[c];
            }
        }
        if (maxF == 0) {
            return -1;
        }
        int count = 0;
        for (int c : reached) {
            if (!chosenBefore[c] && freq[c] == maxF && centreDistance[c] == minD) {
                count++;
            }
        }
        int[] tied = new int[count];
        int k = 0;
        for (int c : reached) {
            if (!chosenBefore[c] && freq[c] == maxF && centreDistance[c] == minD) {
                tied[k++] = c;
            }
        }
        decisions++;
        if (count > 1) {
            m.tieSizes.add(count);
            return tied[tieBreak.choose(tiedDecisions++, tied)];
        }
        return tied[0];
    }
}
