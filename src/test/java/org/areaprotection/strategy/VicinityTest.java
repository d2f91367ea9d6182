package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/** The expanding-square search on its own, with hand-worked bottlenecks. */
class VicinityTest {
    private static Vicinity.Found search(Drawing d, int x, int y, int radius, boolean border) {
        return new Vicinity(d.map(), radius, border).search(d.cell(x, y), new boolean[d.map().cells()], null, 0);
    }

    @Test
    void aDoorIsClosedInItsOwnRowNotInFrontOfIt() {
        // From (2,5) the walls (0..1,4) and (4..6,4) are both in the square at radius 2. Two cells join
        // them either way: the door row (2,4) (3,4) touches both orthogonally, the row in front (2,5)
        // (3,5) only diagonally, so the door row wins.
        Drawing d = Drawing.of(
                ".......",
                ".......",
                ".......",
                ".......",
                "@@..@@@",
                ".......",
                ".......",
                ".......",
                ".......");
        Vicinity.Found f = search(d, 2, 5, 15, true);
        assertNotNull(f);
        assertEquals(2, f.radius());
        assertEquals(2, f.components());
        assertArrayEquals(d.cells(2, 4, 3, 4), f.cells());
    }

    @Test
    void aGapInADiagonalWallIsOneCell() {
        // (2,2) and (4,4) touch (3,3) diagonally: holding (3,3) completes an 8-connected diagonal wall,
        // which no 4-connected walk crosses.
        Drawing d = Drawing.of(
                "@......",
                ".@.....",
                "..@....",
                ".......",
                "....@..",
                ".....@.",
                "......@");
        Vicinity.Found f = search(d, 3, 3, 15, false);
        assertNotNull(f);
        assertEquals(1, f.radius());
        assertArrayEquals(d.cells(3, 3), f.cells());
    }

    @Test
    void aDiagonalChainIsOneObstacle() {
        // the chain is 8-connected, so it is one component and there is no gap to close
        Drawing d = Drawing.of(
                "@......",
                ".@.....",
                "..@....",
                "...@...",
                "....@..",
                ".....@.",
                "......@");
        assertNull(search(d, 5, 1, 15, false));
        assertNull(search(d, 1, 5, 15, false));
    }

    @Test
    void offMapCellsCountAsBlockedOnlyWhenAsked() {
        // row 0 runs between the top edge and the wall in row 1
        Drawing d = Drawing.of(
                ".........",
                "@@@@@@@@.",
                ".........",
                ".........");
        Vicinity.Found f = search(d, 3, 0, 15, true);
        assertNotNull(f);
        assertEquals(1, f.radius());
        // (2,0), (3,0) and (4,0) all close it with one cell; the fixed order takes the first
        assertArrayEquals(d.cells(2, 0), f.cells());
        // the prototype's square, clipped to the map, sees only the wall: one obstacle, no bottleneck
        assertNull(search(d, 3, 0, 15, false));
    }

    @Test
    void amongEqualGapsTheOneOnMorePathsWins() {
        Drawing d = Drawing.of(
                ".........",
                "@@@@@@@@.",
                ".........",
                ".........");
        int[] f = new int[d.map().cells()];
        f[d.cell(4, 0)] = 3;
        Vicinity.Found found = new Vicinity(d.map(), 15, true).search(d.cell(3, 0), new boolean[d.map().cells()], f, 3);
        assertArrayEquals(d.cells(4, 0), found.cells());
    }

    @Test
    void cellsMarkedBlockedJoinTheObstacles() {
        // with the door (3,2) marked as held, the two wall halves are one obstacle
        Drawing d = Drawing.of(
                ".......",
                ".......",
                "@@@.@@@",
                ".......",
                ".......");
        Vicinity v = new Vicinity(d.map(), 2, false);
        assertArrayEquals(d.cells(3, 2), v.search(d.cell(3, 1), new boolean[d.map().cells()], null, 0).cells());
        boolean[] held = new boolean[d.map().cells()];
        held[d.cell(3, 2)] = true;
        assertNull(v.search(d.cell(3, 1), held, null, 0));
    }
}
