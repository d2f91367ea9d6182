package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.List;

/**
 * The prototype's RND ({@code RandomStrategy}) and GRD ({@code RandomOrderGreedyStrategy}) at 9fd796d,
 * run once, after the attackers' first move.
 */
final class SimpleAllocations {
    private SimpleAllocations() {
    }

    /** The attackers' targets in file order (attacker number order), the prototype's map target list. */
    static int[] targets(Match m) {
        int[] t = new int[m.attackers];
        for (int a = 0; a < m.attackers; a++) {
            t[a] = m.instance.attackerTarget(a);
        }
        return t;
    }

    /**
     * RND: the target list shuffled by the given generator, handed out in that order to the defenders
     * without a destination, in list order; defenders beyond the number of targets get none.
     */
    static void random(Match m, JavaRandom rng) {
        int[] t = targets(m);
        rng.shuffle(t, t.length);
        int i = 0;
        for (int d : m.defenderOrder) {
            if (i >= t.length) {
                m.failures.add("defenders beyond the " + t.length + " targets get none (the prototype crashes when they move)");
                return;
            }
            if (m.goal[d] < 0) {
                m.setGoal(d, t[i++]);
            }
        }
    }

    /**
     * GRD: the defenders' list shuffled by {@code Random(111)}, for the rest of the run; each defender
     * in that order takes the free target nearest by BFS distance (first of equals in file order).
     */
    static void greedy(Match m) {
        new JavaRandom(111).shuffle(m.defenderOrder, m.defenderOrder.length);
        List<Integer> available = new ArrayList<>();
        for (int t : targets(m)) {
            available.add(t);
        }
        for (int d : m.defenderOrder) {
            if (available.isEmpty()) {
                m.failures.add("no free target left for a defender (the prototype exits: 'No more available targets')");
                return;
            }
            if (m.goal[d] >= 0) {
                continue;
            }
            int from = m.cell[d];
            m.board.drawBfs(from);
            int[] dist = m.board.grid.field(from);
            int best = -1;
            int bestDist = StaticGrid.INFINITY;
            for (int i = 0; i < available.size(); i++) {
                int t = available.get(i);
                if (dist[t] < bestDist) {
                    bestDist = dist[t];
                    best = i;
                }
            }
            if (best < 0) {
                m.failures.add("prototype stopped with NullPointerException in RandomOrderGreedyStrategy.allocateTargets"
                        + " (no free target reachable from " + m.board.grid.map.format(from) + "); that defender stays");
                continue;
            }
            m.setGoal(d, available.remove(best));
        }
    }
}
