package org.areaprotection.instance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.junit.jupiter.api.Test;

class PrototypeFileTest {
    // 5 columns x 3 rows; '@' at row 1, column 1; 'G' at row 2, column 2 (an obstacle for the prototype)
    static final String GRID = ".....\n.@...\n..G..\n";
    static final String AGENTS = """
            Agents:\s
            3
            0,0,4,2,0
            1,2,3
            2,1,0,0,1
            """;

    private static Instance parse(String text) {
        return PrototypeFile.parse("p.map", "p.map", List.of(text.split("\n")), null, 40);
    }

    @Test
    void headerlessGridRowFirstAgentsBecomeColumnXRowY() {
        Instance inst = parse(GRID + AGENTS);
        GridMap map = inst.map();
        assertEquals(5, map.width());
        assertEquals(3, map.height());
        assertEquals(2, inst.attackers());
        assertEquals(1, inst.defenders());
        assertEquals(40, inst.steps());
        // agent 0 is written row 0, col 4: x = 4, y = 0 (read column-first it would be off this 3-row map)
        assertEquals(map.cell(4, 0), inst.attackerStart(0));
        assertEquals("(4,0)", map.format(inst.attackerStart(0)));
        assertEquals(map.cell(0, 2), inst.attackerTarget(0));
        assertEquals(map.cell(3, 2), inst.defenderStart(0));
        assertEquals(map.cell(0, 1), inst.attackerStart(1));
        assertEquals(map.cell(1, 0), inst.attackerTarget(1));
        assertFalse(map.isPassable(1, 1));
        assertFalse(map.isPassable(2, 2), "the prototype reads only '.' as passable");
        assertTrue(map.isPassable(2, 1));
    }

    @Test
    void movingAiHeaderFormGivesTheSameInstance() {
        Instance plain = parse(GRID + AGENTS);
        Instance withHeader = parse("type octile\nheight 3\nwidth 5\nmap\n" + GRID + AGENTS);
        assertArrayEquals(plain.attackerStarts(), withHeader.attackerStarts());
        assertArrayEquals(plain.attackerTargets(), withHeader.attackerTargets());
        assertArrayEquals(plain.defenderStarts(), withHeader.defenderStarts());
        assertEquals(5, withHeader.map().width());
    }

    @Test
    void malformedFilesNameFileLineAndColumn() {
        assertBad("p.map:8: expected agent line 3 of 3 (the count on line 5)", GRID + "Agents:\n3\n0,0,4,2,0\n1,2,3\n");
        assertBad("p.map:8: more agent lines than the count 2 on line 5", GRID + "Agents:\n2\n0,0,4,2,0\n1,2,3\n2,0,0\n");
        assertBad("p.map:6:3: attacker 0's start (1,1) is an obstacle", GRID + "Agents:\n1\n0,1,1,2,0\n");
        assertBad("p.map:6:3: attacker 0's start (2,2) is an obstacle", GRID + "Agents:\n1\n0,2,2,0,0\n");
        assertBad("p.map:6:3: attacker 0's start (0,3) is off the 5 x 3 map (x in 0..4, y in 0..2)",
                GRID + "Agents:\n1\n0,3,0,2,0\n");
        assertBad("p.map:7:3: defender 0's start (4,0) is also the start of attacker 0 (line 6)",
                GRID + "Agents:\n2\n0,0,4,2,0\n1,0,4\n");
        assertBad("p.map:7:7: attacker 1's target (0,2) is also the target of attacker 0 (line 6) (targets must be distinct)",
                GRID + "Agents:\n2\n0,0,4,2,0\n1,0,3,2,0\n");
        assertBad("p.map:7:3: defender 0's start (0,2) lies on the target of attacker 0 (line 6)",
                GRID + "Agents:\n2\n0,0,4,2,0\n1,2,0\n");
        assertBad("p.map:6: 4 fields; expected id,row,col (a defender) or id,row,col,targetRow,targetCol (an attacker)",
                GRID + "Agents:\n1\n0,0,4,2\n");
        assertBad("p.map:7:1: id 0 is used on line 6 too", GRID + "Agents:\n2\n0,0,4,2,0\n0,2,3\n");
        assertBad("p.map:5:1: number of agents 'x' is not an integer", GRID + "Agents:\nx\n");
        assertBad("p.map:2:3: unknown map character '#' (the prototype reads '.' as passable; G S @ O T W as obstacles)",
                ".....\n.@#..\n..G..\nAgents:\n0\n");
        assertBad("p.map:2:4: row has 3 characters, expected 5", ".....\n.@.\n..G..\nAgents:\n0\n");
        assertBad("p.map:4: no 'Agents:' line after the grid", GRID);
        assertBad("p.map:7: too many rows: header says height 2", "type octile\nheight 2\nwidth 5\nmap\n" + GRID + AGENTS);
    }

    private static void assertBad(String expected, String text) {
        InputException e = assertThrows(InputException.class, () -> parse(text));
        assertEquals(expected, e.getMessage());
        assertFalse(e.getMessage().contains("\n"));
    }
}
