package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

class LraStarMoverTest {
    // The eight ring cells round the pillar of a 3x3 block, clockwise from the top-left corner.
    private static final int[][] RING = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

    private static int[] ring(GridMap map) {
        int[] cells = new int[RING.length];
        for (int i = 0; i < RING.length; i++) {
            cells[i] = map.cell(RING[i][0], RING[i][1]);
        }
        return cells;
    }

    @Test
    void aFullRingRotatesAsOne() {
        GridMap map = GridMap.fromRows("ring", "...", ".@.", "...");
        int[] cells = ring(map);
        int[] goals = new int[8];
        for (int i = 0; i < 8; i++) {
            goals[i] = cells[(i + 2) % 8]; // two cells clockwise: the shortest way is clockwise
        }
        LraStarMover mover = new LraStarMover(map, 8, cells, goals, MoverSettings.DEFAULTS, new SplittableRandom(1));
        assertEquals(8, mover.movePhase(Team.ATTACKERS), "every agent steps into the cell being left");
        for (int i = 0; i < 8; i++) {
            assertEquals(cells[(i + 1) % 8], mover.cellOf(i));
        }
    }

    @Test
    void aCycleOfTwoIsASwapAndStays() {
        GridMap map = GridMap.fromRows("pair", "..");
        LraStarMover mover = new LraStarMover(map, 2, new int[] {0, 1}, new int[] {1, 0}, MoverSettings.DEFAULTS, new SplittableRandom(1));
        assertEquals(0, mover.movePhase(Team.ATTACKERS));
        assertEquals(0, mover.cellOf(0));
        assertEquals(1, mover.cellOf(1));
    }

    @Test
    void aContestedCellGoesToExactlyOneAgent() {
        GridMap map = GridMap.fromRows("t", "...");
        // both want the middle cell; each one's goal is the middle
        for (long seed = 1; seed <= 20; seed++) {
            LraStarMover mover = new LraStarMover(map, 2, new int[] {0, 2}, new int[] {1, 1}, MoverSettings.DEFAULTS, new SplittableRandom(seed));
            assertEquals(1, mover.movePhase(Team.ATTACKERS));
            boolean first = mover.cellOf(0) == 1;
            boolean second = mover.cellOf(1) == 1;
            assertEquals(true, first ^ second);
        }
    }

    @Test
    void theOtherTeamIsAnObstacleAndOnlyTheMovingTeamMoves() {
        GridMap map = GridMap.fromRows("t",
                ".....",
                ".@.@.",
                ".....");
        // attacker at (0,1) wants (4,1); a defender stands on (2,0): the attacker plans below through (2,2)
        int a = map.cell(0, 1);
        int d = map.cell(2, 0);
        LraStarMover mover = new LraStarMover(map, 1, new int[] {a, d}, new int[] {map.cell(4, 1), map.cell(2, 1)}, MoverSettings.DEFAULTS,
                new SplittableRandom(1));
        mover.movePhase(Team.ATTACKERS);
        assertEquals(d, mover.cellOf(1), "defenders stand still in the attackers' phase");
        assertEquals(map.cell(0, 2), mover.cellOf(0), "the way above is blocked by the defender");
        mover.movePhase(Team.DEFENDERS);
        assertEquals(map.cell(0, 2), mover.cellOf(0));
        assertEquals(map.cell(2, 1), mover.cellOf(1));
    }
}
