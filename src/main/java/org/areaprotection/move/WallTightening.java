package org.areaprotection.move;

import org.areaprotection.grid.GridMap;

/**
 * The wall of a failed {@link AStar} search, tightened: a wall cell whose every passable neighbour lies in
 * the side closed off or in the wall (the team-mate a local repair marked beside the agent, with the
 * agent's side all round it) is moved into the side, and each wall cell is listed once.
 *
 * <p>Why it is exact: the side with those cells added is still closed off by the rest of the wall, since
 * each of its cells' neighbours outside it is a static wall or a remaining wall cell. So the certificate
 * and the region ({@link AStar#failureCertificate}, {@link AStar#failureRegion}) say what they said before
 * while the remaining wall holds, whatever the moved cells do, and answer more searches: those of agents
 * for whom the moved cells are not blocked (the plain search after a failed repair, a team-mate's repair
 * in the same room). The start and the goal stay where they are.
 */
final class WallTightening {
    private WallTightening() {
    }

    /**
     * Tightens {@code wall[0..wallLen)} of a side listed in {@code side[0..sideLen)} (written while the
     * array has room, counted beyond). A cell belongs to the side when its record state in {@code rec}
     * (three ints per cell, the state first) is {@code done}, or when it is marked with {@code stamp} in
     * {@code mark} and not a wall cell; the wall's cells are marked with {@code stamp} first unless
     * {@code listedOnce} says they already are (then each is listed once, too). O(wall), nothing allocated.
     *
     * @param neighbours scratch of length 4
     * @return the wall's new length in the high 32 bits, the side's new length in the low 32 bits
     */
    static long tighten(GridMap map, int[] wall, int wallLen, boolean listedOnce, int[] mark, int stamp, int[] rec, int done,
            int[] side, int sideLen, int start, int goal, int[] neighbours) {
        int len = wallLen;
        if (!listedOnce) {
            len = 0;
            for (int i = 0; i < wallLen; i++) {
                int c = wall[i];
                if (mark[c] != stamp) {
                    mark[c] = stamp;
                    wall[len++] = c;
                }
            }
        }
        int kept = 0;
        int sides = sideLen;
        for (int i = 0; i < len; i++) {
            int c = wall[i];
            if (c != start && c != goal && enclosed(map, c, mark, stamp, rec, done, neighbours)) {
                if (sides < side.length) {
                    side[sides] = c;
                }
                sides++;
            } else {
                wall[kept++] = c;
            }
        }
        return ((long) kept << 32) | sides;
    }

    /** Whether every passable neighbour of {@code c} is in the side (its record {@code done}) or marked (the side or the wall). */
    private static boolean enclosed(GridMap map, int c, int[] mark, int stamp, int[] rec, int done, int[] neighbours) {
        int k = map.neighbours(c, neighbours);
        for (int i = 0; i < k; i++) {
            int n = neighbours[i];
            if (mark[n] != stamp && rec[3 * n] != done) {
                return false;
            }
        }
        return true;
    }
}
