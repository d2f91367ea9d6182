package org.areaprotection.strategy;

import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.BoundedBfs;
import org.areaprotection.grid.GridMap;

/**
 * Steps 3 and 4 of {@link CutPlanner}: manning the cut (defenders keep cut cells they are bound for,
 * the others are matched by {@link BottleneckMatching}) and placing the remaining defenders on targets,
 * the closest (defender, cell) pair first. Distances come from one {@link BoundedBfs} reused by every
 * plan on the map. Not thread-safe.
 */
final class CutManning {
    private final GridMap map;
    private final BoundedBfs bfs;

    CutManning(GridMap map) {
        this.map = map;
        this.bfs = new BoundedBfs(map);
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
        bfs.members(cellsOf(s.defenders(), free), free.length);
        int[][] timely = new int[rows.length][];
        for (int i = 0; i < rows.length; i++) {
            int c = rows[i];
            // in time: moves - headStart + margin < dA, so no need to look further than that
            long radius = isTarget[c] ? Integer.MAX_VALUE : (long) dA[c] + s.headStart() - s.margin() - 1;
            timely[i] = distancesToMembers(c, (int) Math.max(-1, Math.min(Integer.MAX_VALUE, radius)));
        }
        int[][] dist = timely;
        int[] match = BottleneckMatching.assign(timely, free.length);
        if (matched(match) < rows.length) {
            int[][] any = new int[rows.length][];
            for (int i = 0; i < rows.length; i++) {
                any[i] = distancesToMembers(rows[i], Integer.MAX_VALUE);
            }
            int[] anyTime = BottleneckMatching.assign(any, free.length);
            if (matched(anyTime) > matched(match)) {
                notes.add("the defenders cannot man every cut cell in time: manning them as early as possible instead");
                match = anyTime;
                dist = any;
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
        long[] keyed = new long[(int) pairs];
        int k = 0;
        // one BFS per cell on the shorter side, each stopping once it has found the whole other side
        if (wanted.length <= free.length) {
            bfs.members(cellsOf(s.defenders(), free), free.length);
            for (int i = 0; i < wanted.length; i++) {
                int[] row = distancesToMembers(wanted[i], Integer.MAX_VALUE);
                for (int j = 0; j < free.length; j++) {
                    keyed[k++] = ((long) row[j] << 32) | ((long) i * free.length + j);
                }
            }
        } else {
            bfs.members(wanted, wanted.length);
            for (int j = 0; j < free.length; j++) {
                int[] col = distancesToMembers(s.defenders()[free[j]], Integer.MAX_VALUE);
                for (int i = 0; i < wanted.length; i++) {
                    keyed[k++] = ((long) col[i] << 32) | ((long) i * free.length + j);
                }
            }
        }
        Arrays.sort(keyed);
        boolean[] defenderTaken = new boolean[free.length];
        int left = Math.min(free.length, wanted.length);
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
        Arrays.fill(out, BottleneckMatching.NONE);
        bfs.distances(start, radius, out.length, out);
        return out;
    }

    private static int[] cellsOf(int[] cellOf, int[] pick) {
        int[] out = new int[pick.length];
        for (int j = 0; j < pick.length; j++) {
            out[j] = cellOf[pick[j]];
        }
        return out;
    }
}
