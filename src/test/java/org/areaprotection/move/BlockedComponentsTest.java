package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayDeque;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * The mover's component labels answer "apart" exactly as a plain flood of the map with the team's closed
 * cells (the cells' codes) blocked: labels made on demand, one component at a time, over stale labels of
 * earlier versions and of the other team.
 */
class BlockedComponentsTest {
    @Test
    void apartIsAPlainFloodsAnswerOnRandomMapsAndCodes() {
        SplittableRandom rng = new SplittableRandom(18);
        for (int m = 0; m < 60; m++) {
            int w = 1 + rng.nextInt(18);
            int h = 1 + rng.nextInt(18);
            boolean[] open = new boolean[w * h];
            for (int c = 0; c < open.length; c++) {
                open[c] = rng.nextInt(10) >= 3;
            }
            GridMap map = new GridMap("random-" + m, w, h, open);
            MoverCells cells = new MoverCells(map);
            BlockedComponents blocked = new BlockedComponents(map, cells, 1, 2);
            for (int version = 0; version < 6; version++) {
                for (int c = 0; c < open.length; c++) {
                    int code = 0;
                    code |= rng.nextInt(5) == 0 ? MoverCells.BLOCKS_ATTACKERS : 0;
                    code |= rng.nextInt(5) == 0 ? MoverCells.BLOCKS_DEFENDERS : 0;
                    cells.planBlock[c] = (byte) code;
                }
                blocked.changed(Team.ATTACKERS);
                blocked.changed(Team.DEFENDERS);
                for (int q = 0; q < 40; q++) {
                    Team team = rng.nextBoolean() ? Team.ATTACKERS : Team.DEFENDERS;
                    int agent = team == Team.ATTACKERS ? 0 : 1;
                    blocked.failed(agent, team, map.cells()); // enough wasted work for the labels to be asked
                    int start = rng.nextInt(open.length);
                    int goal = rng.nextInt(open.length);
                    boolean expected = !reaches(map, cells.planBlock, mask(team), start, goal);
                    assertEquals(expected, blocked.apart(agent, start, goal, team),
                            map.name() + " version " + version + " " + team + " " + start + " -> " + goal);
                }
            }
        }
    }

    private static int mask(Team team) {
        return team == Team.ATTACKERS ? MoverCells.BLOCKS_ATTACKERS : MoverCells.BLOCKS_DEFENDERS;
    }

    /** Whether a flood from an open {@code start} over open cells not closed by {@code mask} meets {@code goal}. */
    private static boolean reaches(GridMap map, byte[] codes, int mask, int start, int goal) {
        if (!map.isPassable(start) || (codes[start] & mask) != 0) {
            return false;
        }
        boolean[] seen = new boolean[map.cells()];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        seen[start] = true;
        queue.add(start);
        while (!queue.isEmpty()) {
            int c = queue.poll();
            if (c == goal) {
                return true;
            }
            int x = c % map.width();
            int y = c / map.width();
            int[][] steps = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};
            for (int[] d : steps) {
                int nx = x + d[0];
                int ny = y + d[1];
                if (nx < 0 || ny < 0 || nx >= map.width() || ny >= map.height()) {
                    continue;
                }
                int n = ny * map.width() + nx;
                if (!seen[n] && map.isPassable(n) && (codes[n] & mask) == 0) {
                    seen[n] = true;
                    queue.add(n);
                }
            }
        }
        return false;
    }
}
