package org.areaprotection.calibration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.Houses;
import org.areaprotection.sim.Placement;
import org.junit.jupiter.api.Test;

/** Windows of a large map: positions, sizes, the 8 orientations cell by cell. */
class FamiliesTest {
    // 5 x 4; the 3 x 3 window at (1, 0) is "@@@" / "..." / "@.." (no symmetry)
    private static final GridMap SOURCE = GridMap.fromRows("src", ".@@@.", "....@", ".@...", "@@@@@");

    private static List<String> rows(GridMap m) {
        List<String> out = new java.util.ArrayList<>();
        for (int y = 0; y < m.height(); y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < m.width(); x++) {
                sb.append(m.isPassable(x, y) ? '.' : '@');
            }
            out.add(sb.toString());
        }
        return out;
    }

    @Test
    void theEightOrientationsTurnAndMirrorTheWindow() {
        List<Candidate> w = Families.windows(SOURCE, "src", 3, 5, new int[] {1, 0, 1, 0}, Families.orientations("8"));
        assertEquals(8, w.size());
        assertEquals(List.of("@@@", "...", "@.."), rows(w.get(0).map()));
        assertEquals("src-x1-y0-r0", w.get(0).label());
        assertEquals(List.of("@.@", "..@", "..@"), rows(w.get(1).map()), "a quarter turn clockwise");
        assertEquals(List.of("..@", "...", "@@@"), rows(w.get(2).map()), "a half turn");
        assertEquals(List.of("@@@", "...", "..@"), rows(w.get(4).map()), "mirrored left-right");
        Set<List<String>> distinct = new HashSet<>();
        for (Candidate c : w) {
            distinct.add(rows(c.map()));
        }
        assertEquals(8, distinct.size(), "an asymmetric window has 8 different orientations");
    }

    @Test
    void windowsStepByTheStrideInsideTheRegionAndTheMap() {
        List<Candidate> w = Families.windows(SOURCE, "src", 2, 2, null, Families.orientations("1"));
        assertEquals(List.of("src-x0-y0-r0", "src-x2-y0-r0", "src-x0-y2-r0", "src-x2-y2-r0"), w.stream().map(Candidate::label).toList());
        assertEquals(List.of(".@", ".."), rows(w.get(0).map()));
        assertEquals(List.of("m1", "r3"), Families.orientations("m1,r3").stream().map(t -> Families.TRANSFORMS[t]).toList());
        assertThrows(InputException.class, () -> Families.orientations("r0,r0"));
        assertThrows(InputException.class, () -> Families.windows(SOURCE, "src", 5, 1, null, List.of(0)));
        assertThrows(InputException.class, () -> Families.windows(SOURCE, "src", 2, 0, null, List.of(0)));
        assertThrows(InputException.class, () -> Families.windows(SOURCE, "src", 2, 1, new int[] {4, 0, 4, 0}, List.of(0)));
        assertFalse(Families.windows(SOURCE, "src", 2, 1, new int[] {0, 0, 9, 9}, List.of(0)).isEmpty());
    }

    @Test
    void theHouseFamilyWidensEveryDoorAndHoldsTheCommittedMaps() throws Exception {
        List<Candidate> h = Families.houses(List.of(3, 5), "both");
        assertEquals(List.of("house-d3", "house-d5", "ruins-d3", "ruins-d5"), h.stream().map(Candidate::label).toList());
        GridMap rooms = GridMap.load(java.nio.file.Path.of("maps/orthogonal-rooms.map"));
        GridMap ruins = GridMap.load(java.nio.file.Path.of("maps/ruins.map"));
        assertEquals(rows(rooms), rows(h.get(0).map()), "3-cell doors: the committed orthogonal rooms");
        assertEquals(rows(ruins), rows(h.get(2).map()), "3-cell doors, ruined: the committed ruins");
        // 13 doors, each two cells wider, nothing else changed
        assertEquals(rooms.freeCells() + 26, h.get(1).map().freeCells());
        List<String> a = rows(rooms);
        List<String> b = rows(h.get(1).map());
        for (int y = 0; y < a.size(); y++) {
            for (int x = 0; x < a.get(y).length(); x++) {
                if (a.get(y).charAt(x) != b.get(y).charAt(x)) {
                    assertEquals('@', a.get(y).charAt(x), "only walls open, at " + x + "," + y);
                }
            }
        }
        assertThrows(InputException.class, () -> Families.houses(List.of(8), "none"));
        assertThrows(InputException.class, () -> Families.houses(List.of(), "none"));
        assertThrows(InputException.class, () -> Families.houses(List.of(3), "rubble"));
    }

    @Test
    void aReducedMapKeepsABlockFreeWhenAtLeastHalfOfItIs() {
        // 4 x 4 in 2 x 2 blocks: 4 free, 2 free (top row), 1 free, 0 free (bottom row)
        GridMap m = GridMap.fromRows("m", "..@.", "..@.", ".@@@", "@@@@");
        GridMap r = Families.reduced(m, 200);
        assertEquals(List.of("..", "@@"), rows(r), "blocks with 4 and 2 free cells are free, 1 and 0 are not");
        assertEquals(List.of("."), rows(Families.reduced(GridMap.fromRows("n", "...@@", "..@@@", "@@@@@", "@@@@@", "@@@@@"), 300)),
                "5 of 9 free; the cells past the last whole block are left out");
        assertEquals(rows(m), rows(Families.reduced(m, 100)));
        // 4 columns to 3 (factor 1.33): blocks of columns 0, 1 and 2 (column 3 fills no block); rows likewise
        assertEquals(List.of("..@", "..@", ".@@"), rows(Families.reduced(m, 133)));
        assertEquals(List.of("m-s1.33"), List.of(Families.reduced(m, 133).name()));
        assertThrows(InputException.class, () -> Families.reduced(m, 99));
        assertThrows(InputException.class, () -> Families.reduced(m, 500));
        assertEquals(512, Families.scale("5.12"));
        assertEquals(450, Families.scale("4.5"));
        assertEquals(400, Families.scale("4"));
        assertEquals("5.12 4.5 4 4.05", Families.scaleText(512) + " " + Families.scaleText(450) + " " + Families.scaleText(400) + " "
                + Families.scaleText(405));
        assertThrows(InputException.class, () -> Families.scale("5.123"));
        assertThrows(InputException.class, () -> Families.scale("x"));
    }

    @Test
    void theFreeShareDecidesWhichBlocksOfAReducedMapAreFree() {
        // 2 x 2 blocks with 4, 2 (top row), 1 and 0 (bottom row) free cells
        GridMap m = GridMap.fromRows("m", "..@.", "..@.", ".@@@", "@@@@");
        assertEquals(rows(Families.reduced(m, 200)), rows(Families.reduced(m, 200, 50)), "50% is the default");
        assertEquals(List.of("..", ".@"), rows(Families.reduced(m, 200, 25)), "a quarter: 1 of 4 is enough");
        assertEquals(List.of("..", ".@"), rows(Families.reduced(m, 200, 1)), "any free cell");
        assertEquals(List.of(".@", "@@"), rows(Families.reduced(m, 200, 51)), "more than half: 2 of 4 is not enough");
        assertEquals(List.of(".@", "@@"), rows(Families.reduced(m, 200, 100)), "all of it");
        assertEquals(List.of("m-s2-f25", "m-s2"), List.of(Families.reduced(m, 200, 25).name(), Families.reduced(m, 200, 50).name()));
        // blocks of unequal size (factor 1.5: columns 0 and 1-2, rows likewise): 1 of 1, 1 of 2 (top row), 2 of 2, 1 of 4
        assertEquals(List.of("..", ".@"), rows(Families.reduced(m, 150, 26)));
        assertEquals(List.of("..", ".."), rows(Families.reduced(m, 150, 25)));
        assertEquals(List.of(".@", ".@"), rows(Families.reduced(m, 150, 51)));
        assertEquals(rows(m), rows(Families.reduced(m, 100, 90)), "1:1 copies the map whatever the share");
        assertThrows(InputException.class, () -> Families.reduced(m, 200, 0));
        assertThrows(InputException.class, () -> Families.reduced(m, 200, 101));
    }

    @Test
    void theHouseFamilyHolesTheWallsAndMovesTheSeparatedDefendersToEachRoom() throws Exception {
        assertEquals(List.of(Houses.Damage.NONE, Houses.Damage.RUINS), Families.damages("both"));
        assertEquals(List.of(Houses.Damage.HOLES, Houses.Damage.NONE), Families.damages("holes,none"));
        assertEquals(3, Families.damages("all").size());
        assertThrows(InputException.class, () -> Families.damages("none,none"));
        Placement separated = new Placement(new Rect(1, 1, 20, 20), new Rect(23, 1, 42, 20), new Rect(50, 40, 69, 59));
        List<Candidate> h = Families.houses(List.of(2), List.of(Houses.Damage.NONE, Houses.Damage.HOLES), List.of("B", "F"), separated);
        assertEquals(List.of("house-d2-sB", "house-d2-sF", "holes-d2-sB", "holes-d2-sF"), h.stream().map(Candidate::label).toList());
        assertEquals(Set.of("separated"), h.get(1).areas().keySet(), "only the separated placement moves");
        Placement f = h.get(1).areas().get("separated");
        assertEquals(Houses.ROOMS.get("F"), f.defenders());
        assertEquals(separated.attackers(), f.attackers());
        assertEquals(separated.targets(), f.targets());
        assertEquals(separated, h.get(0).areas().get("separated"), "room B is the scenario's rectangle");
        // every room rectangle lies on free cells of the intact house, and holes only open walls of it
        GridMap intact = h.get(0).map();
        for (Rect room : Houses.ROOMS.values()) {
            for (int y = room.y0(); y <= room.y1(); y++) {
                for (int x = room.x0(); x <= room.x1(); x++) {
                    assertTrue(intact.isPassable(x, y), room + " at " + x + "," + y);
                }
            }
        }
        GridMap holed = h.get(2).map();
        GridMap ruins = Families.houses(List.of(2), "ruins").get(0).map();
        assertTrue(holed.freeCells() > intact.freeCells() && holed.freeCells() > ruins.freeCells());
        for (int y = 0; y < intact.height(); y++) {
            for (int x = 0; x < intact.width(); x++) {
                if (intact.isPassable(x, y)) {
                    assertTrue(holed.isPassable(x, y), "holes close nothing, at " + x + "," + y);
                }
                if (ruins.isPassable(x, y) && !intact.isPassable(x, y)) {
                    assertTrue(holed.isPassable(x, y), "every wall the ruins open is open, at " + x + "," + y);
                }
            }
        }
        assertThrows(InputException.class, () -> Families.houses(List.of(2), List.of(Houses.Damage.NONE), List.of("Z"), separated));
        assertThrows(InputException.class, () -> Families.houses(List.of(2), List.of(Houses.Damage.NONE), List.of("B", "B"), separated));
        assertThrows(InputException.class, () -> Families.houses(List.of(2), List.of(Houses.Damage.NONE), List.of("B"), null));
        assertThrows(InputException.class, () -> Families.houses(List.of(2), List.of(), List.of(), null));
    }

    @Test
    void closingPocketsBlocksWhatTheLargestComponentCannotReach() {
        Candidate open = new Candidate("a", GridMap.fromRows("a", "..@.", "..@@", "@@@."), "two pockets");
        Candidate whole = new Candidate("b", GridMap.fromRows("b", "..", ".."), "one component");
        List<Candidate> closed = Families.closePockets(List.of(open, whole));
        assertEquals(List.of("..@@", "..@@", "@@@@"), rows(closed.get(0).map()));
        assertEquals("two pockets, pockets closed", closed.get(0).description());
        assertEquals("a", closed.get(0).label());
        assertTrue(closed.get(1) == whole, "a map of one component is kept as it is");
    }
}
