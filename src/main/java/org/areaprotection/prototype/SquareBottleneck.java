package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;

/**
 * The prototype's bottleneck finder ({@code Square} at 9fd796d): square rings of growing radius (1 to
 * 15) around a cell; only obstacle cells inside the map count (the border is not an obstacle). At the
 * first radius where the obstacles seen so far fall into two or more 8-connected groups, the bottleneck
 * is a greedy king-move walk from the cell of the first group closest (Manhattan) to the other groups'
 * cells to that cell, both ends excluded; the walk is not checked against obstacles. No such radius:
 * no bottleneck.
 *
 * <p>Groups are formed exactly as the prototype merges its lists (pairs in list order, the first list
 * absorbing the second), because which group is "first" and the order of its cells decide the walk.
 * O(r^2) per radius for the r^2 obstacle cells in the square.
 */
final class SquareBottleneck {
    static final int LIMIT = 15;

    private final GridMap map;
    private final int[] indexOf;
    private final int[] indexStamp;
    private int stamp;

    SquareBottleneck(GridMap map) {
        this.map = map;
        this.indexOf = new int[map.cells()];
        this.indexStamp = new int[map.cells()];
    }

    /** The bottleneck around {@code center}, cells in walk order, or null. */
    int[] find(int center) {
        int w = map.width();
        int cr = center / w;
        int cc = center % w;
        List<Integer> earlier = new ArrayList<>();
        for (int d = 1; d <= LIMIT; d++) {
            List<Integer> ring = ring(cr, cc, d);
            List<Integer> obstacles = new ArrayList<>(ring);
            obstacles.addAll(earlier);
            if (!obstacles.isEmpty()) {
                List<List<Integer>> groups = groups(obstacles);
                if (groups.size() >= 2) {
                    List<Integer> rest = new ArrayList<>();
                    for (int g = 1; g < groups.size(); g++) {
                        rest.addAll(groups.get(g));
                    }
                    return walk(closest(groups.get(0), rest));
                }
            }
            earlier.addAll(ring);
        }
        return null;
    }

    /** The ring's obstacle cells in the prototype's order: top, right, bottom, left side. */
    private List<Integer> ring(int cr, int cc, int d) {
        List<Integer> out = new ArrayList<>();
        for (int c = cc - d; c < cc + d; c++) {
            addObstacle(cr - d, c, out);
        }
        for (int r = cr - d; r < cr + d; r++) {
            addObstacle(r, cc + d, out);
        }
        for (int c = cc + d; c > cc - d; c--) {
            addObstacle(cr + d, c, out);
        }
        for (int r = cr + d; r > cr - d; r--) {
            addObstacle(r, cc - d, out);
        }
        return out;
    }

    private void addObstacle(int r, int c, List<Integer> out) {
        if (r >= 0 && c >= 0 && r < map.height() && c < map.width() && !map.isPassable(c, r)) {
            out.add(r * map.width() + c);
        }
    }

    /** The 8-connected groups in the order and with the cell order the prototype's merging leaves. */
    private List<List<Integer>> groups(List<Integer> cells) {
        int n = cells.size();
        if (++stamp == 0) {
            Arrays.fill(indexStamp, 0);
            stamp = 1;
        }
        for (int i = 0; i < n; i++) {
            indexOf[cells.get(i)] = i;
            indexStamp[cells.get(i)] = stamp;
        }
        List<List<Integer>> groups = new ArrayList<>();
        @SuppressWarnings("unchecked")
        List<Integer>[] groupOf = new List[n];
        for (int i = 0; i < n; i++) {
            List<Integer> g = new ArrayList<>();
            g.add(cells.get(i));
            groups.add(g);
            groupOf[i] = g;
        }
        int w = map.width();
        int[] adjacent = new int[8];
        for (int i = 0; i < n; i++) {
            int cell = cells.get(i);
            int r = cell / w;
            int c = cell % w;
            int k = 0;
            for (int dr = -1; dr <= 1; dr++) {
                for (int dc = -1; dc <= 1; dc++) {
                    int rr = r + dr;
                    int cc2 = c + dc;
                    if ((dr != 0 || dc != 0) && rr >= 0 && cc2 >= 0 && rr < map.height() && cc2 < w) {
                        int other = rr * w + cc2;
                        if (indexStamp[other] == stamp) {
                            adjacent[k++] = indexOf[other];
                        }
                    }
                }
            }
            Arrays.sort(adjacent, 0, k);
            for (int a = 0; a < k; a++) {
                List<Integer> mine = groupOf[i];
                List<Integer> theirs = groupOf[adjacent[a]];
                if (mine != theirs) {
                    mine.addAll(theirs);
                    for (int x : theirs) {
                        groupOf[indexOf[x]] = mine;
                    }
                    for (int g = 0; g < groups.size(); g++) {
                        if (groups.get(g) == theirs) {
                            groups.remove(g);
                            break;
                        }
                    }
                }
            }
        }
        return groups;
    }

    /** The first pair (in iteration order) at the smallest Manhattan distance. */
    private int[] closest(List<Integer> first, List<Integer> rest) {
        int w = map.width();
        int best = Integer.MAX_VALUE;
        int[] pair = new int[2];
        for (int a : first) {
            for (int b : rest) {
                int d = Math.abs(a / w - b / w) + Math.abs(a % w - b % w);
                if (d < best) {
                    best = d;
                    pair[0] = a;
                    pair[1] = b;
                }
            }
        }
        return pair;
    }

    /** The king walk: each step the last of the 9 moves (row-major over -1..1) that gets closer. */
    private int[] walk(int[] pair) {
        int w = map.width();
        int r = pair[0] / w;
        int c = pair[0] % w;
        int tr = pair[1] / w;
        int tc = pair[1] % w;
        List<Integer> path = new ArrayList<>();
        while (r != tr || c != tc) {
            int current = Math.abs(r - tr) + Math.abs(c - tc);
            int dr = 0;
            int dc = 0;
            for (int i = -1; i <= 1; i++) {
                for (int j = -1; j <= 1; j++) {
                    if (Math.abs(r + i - tr) + Math.abs(c + j - tc) < current) {
                        dr = i;
                        dc = j;
                    }
                }
            }
            r += dr;
            c += dc;
            path.add(r * w + c);
        }
        path.remove(path.size() - 1);
        int[] out = new int[path.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = path.get(i);
        }
        return out;
    }
}
