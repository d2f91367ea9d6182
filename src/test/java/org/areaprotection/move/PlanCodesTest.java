package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** The per-cell codes A* reads ({@link MoverCells#planBlock}) say what the occupants and settled cells say, after every phase. */
class PlanCodesTest {
    private static final String[] ROOMS = {
        "........@........",
        "........@........",
        "...@@...@...@@...",
        "........@........",
        "@@@@.@@@@@@@.@@@@",
        "........@........",
        "...@@.......@@...",
        "........@........",
    };

    @Test
    void theCodesFollowTheOccupantsAndSettledCells() {
        GridMap map = GridMap.fromRows("rooms", ROOMS);
        for (boolean avoidSettled : new boolean[] {true, false}) {
            MoverCells pooled = map.scratch().take(MoverCells.class, () -> new MoverCells(map));
            map.scratch().give(pooled); // the pool hands it to the next mover
            int m = 12;
            int n = 12;
            int[] free = new int[map.freeCells()];
            for (int c = 0, k = 0; c < map.cells(); c++) {
                if (map.isPassable(c)) {
                    free[k++] = c;
                }
            }
            int[] starts = java.util.Arrays.copyOf(free, m + n);
            int[] goals = new int[m + n];
            for (int a = 0; a < m + n; a++) {
                goals[a] = free[free.length - 1 - (a % m)];
            }
            goals[m] = starts[m]; // one defender starts on its goal: settled from the first phase
            LraStarMover mover = new LraStarMover(map, m, starts, goals, MoverSettings.DEFAULTS.withAvoidSettled(avoidSettled),
                    new SplittableRandom(3));
            assertEquals(0, pooled.occupant[starts[0]], "the mover took the pooled arrays");
            int settledSeen = 0;
            for (int t = 0; t < 60; t++) {
                for (Team team : Team.values()) {
                    mover.movePhase(team);
                    for (int a = 0; a < m; a++) {
                        if (mover.cellOf(a) == goals[a]) {
                            mover.freeze(a);
                        }
                    }
                    for (int c = 0; c < map.cells(); c++) {
                        int o = pooled.occupant[c];
                        int expected = o < 0 ? 0 : o < m ? MoverCells.BLOCKS_DEFENDERS : MoverCells.BLOCKS_ATTACKERS;
                        if (avoidSettled && pooled.settled[c]) {
                            expected = MoverCells.BLOCKS_ATTACKERS | MoverCells.BLOCKS_DEFENDERS;
                            settledSeen++;
                        }
                        assertEquals(expected, pooled.planBlock[c], "cell " + map.format(c) + " after phase " + t + " " + team);
                    }
                }
            }
            assertTrue(!avoidSettled || settledSeen > 0, "settled cells were met");
            mover.release();
            for (int c = 0; c < map.cells(); c++) {
                assertEquals(0, pooled.planBlock[c], "idle again");
            }
        }
    }
}
