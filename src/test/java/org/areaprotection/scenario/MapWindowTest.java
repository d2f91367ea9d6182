package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** A turned crop keeps the characters and turns as calibrate's windows do (MapWindow is their one definition). */
class MapWindowTest {
    // 5 x 4; the 3 x 3 crop at (1, 0) is "T@W" / "..." / "@.." (no symmetry)
    private static final String TEXT = "type octile\nheight 4\nwidth 5\nmap\n.T@W.\n....@\n.@...\n@@@@@\n";

    private static List<String> rows(String map) {
        return map.lines().skip(4).toList();
    }

    @Test
    void turnedAndMirroredCropsKeepTheCharacters() {
        assertEquals(List.of("T@W", "...", "@.."), rows(MapMaker.crop("t", TEXT, 1, 0, 3, 3, 0)));
        assertEquals(List.of("@.T", "..@", "..W"), rows(MapMaker.crop("t", TEXT, 1, 0, 3, 3, 1)), "a quarter turn clockwise");
        assertEquals(List.of("W@T", "...", "..@"), rows(MapMaker.crop("t", TEXT, 1, 0, 3, 3, 4)), "mirrored left-right");
        // m3: mirrored, then three quarter turns clockwise (one counter-clockwise)
        assertEquals(List.of("T.@", "@..", "W.."), rows(MapMaker.crop("t", TEXT, 1, 0, 3, 3, 7)));
        assertTrue(MapMaker.crop("t", TEXT, 1, 0, 3, 3, 7).startsWith("type octile\nheight 3\nwidth 3\nmap\nT.@\n"));
        assertThrows(IllegalArgumentException.class, () -> MapMaker.crop("t", TEXT, 0, 0, 3, 2, 1));
        assertThrows(IllegalArgumentException.class, () -> MapWindow.source(3, 0, 3, 0));
        assertThrows(IllegalArgumentException.class, () -> MapWindow.source(0, 0, 3, 8));
    }

    @Test
    void aReducedBlockIsFreeWhenHalfOfItIsElseItsCommonestObstacle() {
        // 2 x 2 blocks: 2 free (free), 1 free with T T @ (T), 0 free with W W @ @ (@: a tie goes to the lower character)
        org.areaprotection.grid.GridMap m = org.areaprotection.grid.GridMap.parse("m",
                "type octile\nheight 2\nwidth 6\nmap\n.TT.WW\n@.T@@@\n");
        assertEquals(List.of(".T@"), List.of(MapWindow.reducedRows(m, 200)));
        assertEquals(List.of(".TT.WW", "@.T@@@"), List.of(MapWindow.reducedRows(m, 100)));
        assertThrows(IllegalArgumentException.class, () -> MapWindow.reducedRows(m, 300));
    }

    @Test
    void closingPocketsBlocksFreeCellsOutsideTheLargestComponent() {
        String text = "type octile\nheight 3\nwidth 5\nmap\n..T.T\n..TTT\nTTT.@\n";
        assertEquals("type octile\nheight 3\nwidth 5\nmap\n..TTT\n..TTT\nTTTT@\n", MapMaker.closePockets("p", text));
        String one = "type octile\nheight 2\nwidth 2\nmap\n..\n.@\n";
        assertEquals(one, MapMaker.closePockets("q", one), "one component: unchanged");
    }
}
