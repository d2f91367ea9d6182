package org.areaprotection.grid;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.areaprotection.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.RepoFiles;

class GridMapTest {
    private static final String SMALL = "type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n";

    @Test
    void readsCellsRowMajorWithXAsColumn() {
        GridMap map = GridMap.parse("small", SMALL);
        assertEquals(3, map.width());
        assertEquals(2, map.height());
        assertTrue(map.isPassable(0, 0));
        assertFalse(map.isPassable(1, 0));
        assertFalse(map.isPassable(2, 0));
        assertTrue(map.isPassable(0, 1)); // G
        assertTrue(map.isPassable(1, 1)); // S
        assertFalse(map.isPassable(2, 1)); // W is blocked here
        assertEquals(3, map.freeCells());
        assertEquals(4, map.cell(1, 1));
        assertEquals(1, map.x(4));
        assertEquals(1, map.y(4));
    }

    @Test
    void acceptsCrlfAndMissingFinalNewline() {
        GridMap lf = GridMap.parse("a", SMALL);
        GridMap crlf = GridMap.parse("b", SMALL.replace("\n", "\r\n"));
        GridMap noFinal = GridMap.parse("c", SMALL.substring(0, SMALL.length() - 1));
        assertArrayEquals(lf.passability(), crlf.passability());
        assertArrayEquals(lf.passability(), noFinal.passability());
    }

    @Test
    void neighboursAreFourConnectedAndRespectEdges() {
        GridMap map = GridMap.fromRows("n", "...", ".@.", "...");
        int[] out = new int[4];
        assertEquals(2, map.neighbours(map.cell(0, 0), out));
        assertArrayEquals(new int[] {1, 3}, java.util.Arrays.copyOf(out, 2));
        assertEquals(2, map.neighbours(map.cell(1, 0), out)); // (1,1) is blocked
        assertTrue(map.adjacent(map.cell(2, 0), map.cell(2, 1)));
        assertFalse(map.adjacent(map.cell(2, 0), map.cell(0, 1))); // wrap-around is not adjacency
    }

    @Test
    void distanceFieldsAreExactAndCached() {
        GridMap map = GridMap.fromRows("d",
                ".....",
                ".@@@.",
                "...@.");
        int goal = map.cell(2, 2);
        int[] field = map.distances().to(goal);
        assertEquals(0, field[goal]);
        assertEquals(2, field[map.cell(0, 2)]);
        assertEquals(4, field[map.cell(0, 0)]);
        assertEquals(10, field[map.cell(4, 2)]); // all the way around the wall
        assertEquals(DistanceFields.UNREACHABLE, field[map.cell(1, 1)]);
        assertTrue(field != map.distances().to(goal), "each call returns a copy");
        assertEquals(4, map.distances().field(goal).at(map.cell(0, 0)));
    }

    private static String error(String text) {
        return assertThrows(InputException.class, () -> GridMap.parse("m.map", text)).getMessage();
    }

    @Test
    void malformedFilesNameFileLineAndColumn() {
        assertEquals("m.map: empty map file", error(""));
        assertEquals("m.map:2:1: expected header line 'height ...', found 'width 3'", error("type octile\nwidth 3\nheight 2\nmap\n...\n...\n"));
        assertEquals("m.map:2:8: height must be positive, got -2", error("type octile\nheight -2\nwidth 3\nmap\n"));
        assertEquals("m.map:3:7: width 'x' is not a number", error("type octile\nheight 2\nwidth x\nmap\n"));
        assertEquals("m.map:6: too few rows: header says height 2, found 1", error("type octile\nheight 2\nwidth 3\nmap\n...\n"));
        assertEquals("m.map:6:3: row has 2 characters, header says width 3", error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"));
        assertEquals("m.map:5:2: unknown map character 'x' (passable: . G S; blocked: @ O T W)", error("type octile\nheight 2\nwidth 3\nmap\n.x.\n...\n"));
        assertEquals("m.map:4: missing header line 'map'", error("type octile\nheight 2\nwidth 3\n"));
        assertEquals("m.map:7: too many rows: header says height 2", error("type octile\nheight 2\nwidth 3\nmap\n...\n...\n...\n"));
    }

    @Test
    void missingFileIsBadInput(@TempDir Path dir) {
        Path missing = dir.resolve("none.map");
        InputException e = assertThrows(InputException.class, () -> GridMap.load(missing));
        assertEquals(missing + ": no such file", e.getMessage());
    }

    @Test
    void loadsTheMovingAiFilesWithTheirQuirks() throws Exception {
        Path berlin = RepoFiles.movingAi("Berlin_1_256.map");
        GridMap b = GridMap.load(berlin); // no final newline
        assertEquals(256, b.width());
        assertEquals(47540, b.freeCells());
        GridMap df = GridMap.load(RepoFiles.movingAi("darkforest.map"));
        assertEquals(512, df.width());
        assertEquals(99759, df.freeCells());
        String crlf = Files.readString(RepoFiles.movingAi("den312d.map")).replace("\n", "\r\n");
        assertEquals(GridMap.load(RepoFiles.movingAi("den312d.map")).freeCells(), GridMap.parse("den", crlf).freeCells());
    }

    @Test
    void rectParsingAndFit() {
        GridMap map = GridMap.fromRows("r", "....", ".@..");
        Rect r = Rect.parse("1,0,2,1", "--area");
        assertTrue(r.fits(map));
        assertArrayEquals(new int[] {1, 2, 6}, r.freeCells(map));
        assertFalse(Rect.parse("0,0,4,1", "--area").fits(map));
        assertEquals("--area '1,2,3': expected x0,y0,x1,y1 (inclusive corners)",
                assertThrows(InputException.class, () -> Rect.parse("1,2,3", "--area")).getMessage());
        assertEquals("--area '3,0,1,1': x1,y1 must not be smaller than x0,y0",
                assertThrows(InputException.class, () -> Rect.parse("3,0,1,1", "--area")).getMessage());
    }

    @Test
    void keepsEachCellsCharacterAsTerrain() {
        GridMap map = GridMap.parse("small", SMALL); // .@T / GSW
        assertEquals(".@TGSW", new String(map.terrain()));
        assertEquals('W', map.terrain(5));
        GridMap made = new GridMap("made", 2, 1, new boolean[] {true, false});
        assertEquals(".@", new String(made.terrain()));
    }

    @Test
    void loadReadsThePrototypesGridByItsOwnRule(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("proto.txt");
        Files.writeString(file, "..G\n.@.\nAgents:\n0\n");
        GridMap map = GridMap.load(file);
        assertEquals(3, map.width());
        assertEquals(2, map.height());
        assertEquals("proto.txt", map.name());
        assertFalse(map.isPassable(2), "the prototype reads G as an obstacle, MovingAI as passable");
        assertEquals('G', map.terrain(2));
        assertTrue(error("..G\n.X.\nAgents:\n0\n").contains("m.map:2:2: unknown map character 'X'"));
    }
}
