package org.areaprotection.scenario;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;

/**
 * Minimum vertex cut between two sets of cells of a grid map, for the tests: the fewest passable cells
 * whose removal leaves no 4-connected path from any free cell of {@code from} to any free cell of
 * {@code to}. Any cell may be cut, the rectangles' own included (so the cut is at most the smaller
 * rectangle). Max-flow by shortest augmenting paths on the split graph (cell in -> out capacity 1,
 * moves capacity "infinite"); the cuts in question are small, so few augmentations are needed.
 */
final class MinVertexCut {
    private static final int INF = 1 << 29;
    private final int[] head;
    private int[] next = new int[1024];
    private int[] to = new int[1024];
    private int[] cap = new int[1024];
    private int edges;

    private MinVertexCut(int nodes) {
        head = new int[nodes];
        Arrays.fill(head, -1);
    }

    /** The cut cells (one minimum cut); its size is the minimum number of cells. */
    static List<Integer> between(GridMap map, Rect from, Rect toRect) {
        int n = map.cells();
        MinVertexCut g = new MinVertexCut(2 * n + 2);
        int s = 2 * n;
        int t = 2 * n + 1;
        int[] nb = new int[4];
        for (int c = 0; c < n; c++) {
            if (!map.isPassable(c)) {
                continue;
            }
            g.add(2 * c, 2 * c + 1, 1);
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                g.add(2 * c + 1, 2 * nb[i], INF);
            }
        }
        for (int c : from.freeCells(map)) {
            g.add(s, 2 * c, INF);
        }
        for (int c : toRect.freeCells(map)) {
            g.add(2 * c + 1, t, INF);
        }
        while (g.augment(s, t)) {
            // each augmentation adds one unit: at most the cut size many rounds
        }
        boolean[] seen = g.reachable(s);
        List<Integer> cut = new ArrayList<>();
        for (int c = 0; c < n; c++) {
            if (map.isPassable(c) && seen[2 * c] && !seen[2 * c + 1]) {
                cut.add(c);
            }
        }
        return cut;
    }

    private void add(int u, int v, int c) {
        if (edges + 2 > to.length) {
            next = Arrays.copyOf(next, to.length * 2);
            cap = Arrays.copyOf(cap, to.length * 2);
            to = Arrays.copyOf(to, to.length * 2);
        }
        to[edges] = v;
        cap[edges] = c;
        next[edges] = head[u];
        head[u] = edges++;
        to[edges] = u;
        cap[edges] = 0;
        next[edges] = head[v];
        head[v] = edges++;
    }

    private boolean augment(int s, int t) {
        int[] via = new int[head.length];
        Arrays.fill(via, -1);
        int[] queue = new int[head.length];
        int qh = 0;
        int qt = 0;
        queue[qt++] = s;
        via[s] = -2;
        while (qh < qt && via[t] == -1) {
            int u = queue[qh++];
            for (int e = head[u]; e >= 0; e = next[e]) {
                if (cap[e] > 0 && via[to[e]] == -1) {
                    via[to[e]] = e;
                    queue[qt++] = to[e];
                }
            }
        }
        if (via[t] == -1) {
            return false;
        }
        for (int v = t; v != s; v = to[via[v] ^ 1]) {
            cap[via[v]] -= 1;
            cap[via[v] ^ 1] += 1;
        }
        return true;
    }

    private boolean[] reachable(int s) {
        boolean[] seen = new boolean[head.length];
        int[] queue = new int[head.length];
        int qh = 0;
        int qt = 0;
        queue[qt++] = s;
        seen[s] = true;
        while (qh < qt) {
            int u = queue[qh++];
            for (int e = head[u]; e >= 0; e = next[e]) {
                if (cap[e] > 0 && !seen[to[e]]) {
                    seen[to[e]] = true;
                    queue[qt++] = to[e];
                }
            }
        }
        return seen;
    }
}
