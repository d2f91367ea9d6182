package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.junit.jupiter.api.Test;

/**
 * The acceptance check on the drawn houses: every way from the attackers' rectangle to the targets'
 * passes doors a few defenders could close, i.e. the minimum vertex cut is small next to the 100
 * targets. The max-flow helper is checked first on maps whose cuts are known by hand.
 */
class MinVertexCutTest {
    @Test
    void cutOfHandMadeMapsIsTheDoorWidth() {
        GridMap oneDoor = GridMap.fromRows("one door",
                "....@....",
                "....@....",
                ".........",
                "....@....",
                "....@....");
        List<Integer> door = MinVertexCut.between(oneDoor, new Rect(0, 0, 1, 4), new Rect(7, 0, 8, 4));
        assertEquals(1, door.size());
        assertEquals(2, oneDoor.y(door.get(0))); // the door's row (the cell in it, or one either side)
        GridMap twoDoors = GridMap.fromRows("two doors",
                "....@....",
                ".........",
                "....@....",
                "....@....",
                ".........");
        assertEquals(2, MinVertexCut.between(twoDoors, new Rect(0, 0, 1, 4), new Rect(7, 0, 8, 4)).size());
        GridMap open = GridMap.fromRows("open", ".....", ".....", ".....");
        // nothing in the way: the cut is a whole column, 3 cells
        assertEquals(3, MinVertexCut.between(open, new Rect(0, 0, 0, 2), new Rect(4, 0, 4, 2)).size());
        // a diagonal staircase of walls blocks 4-connected moves
        GridMap stairs = GridMap.fromRows("stairs",
                "..@...",
                "...@..",
                "....@.",
                "......");
        assertEquals(1, MinVertexCut.between(stairs, new Rect(0, 0, 0, 0), new Rect(5, 0, 5, 0)).size());
    }

    @Test
    void orthogonalRoomsAndRuinsHaveSmallCuts() {
        Scenario s = Scenario.load(Path.of("scenarios/paper.scenario"));
        for (String map : List.of("orthogonal-rooms", "ruins")) {
            for (String placement : List.of("overlap", "separated")) {
                Cell c = s.cells(map, placement).get(0);
                List<Integer> cut = MinVertexCut.between(c.map(), c.areas().attackers(), c.areas().targets());
                // 100 targets behind doors of 3 cells: a handful of defenders can close every way in
                assertTrue(cut.size() <= 12, map + " " + placement + ": cut " + cut.size() + " cells");
                assertTrue(cut.size() * 8 <= c.attackers(), map + ": cut " + cut.size() + " not small next to " + c.attackers());
            }
        }
        Cell rooms = s.cells("orthogonal-rooms", "overlap").get(0);
        // the two 3-cell doors of the target room
        assertEquals(6, MinVertexCut.between(rooms.map(), rooms.areas().attackers(), rooms.areas().targets()).size());
    }

    /**
     * The calibrated crops (maps/README.md): the dark forest drawn at 4.8:1 puts its targets behind a cut
     * of 8 cells, from either team's rectangle; the waterfront's window needs 16 cells to shut the
     * attackers out and 27 between the separated defenders and the targets (they start on the far side).
     */
    @Test
    void cropsCutTheWayInAsTheMapsReadmeStates() {
        Scenario s = Scenario.load(Path.of("scenarios/paper.scenario"));
        Cell df = s.cells("dark-forest", "separated").get(0);
        assertEquals(8, MinVertexCut.between(df.map(), df.areas().attackers(), df.areas().targets()).size());
        assertEquals(8, MinVertexCut.between(df.map(), df.areas().defenders(), df.areas().targets()).size());
        Cell wf = s.cells("waterfront", "separated").get(0);
        assertEquals(16, MinVertexCut.between(wf.map(), wf.areas().attackers(), wf.areas().targets()).size());
        assertEquals(27, MinVertexCut.between(wf.map(), wf.areas().defenders(), wf.areas().targets()).size());
    }
}
