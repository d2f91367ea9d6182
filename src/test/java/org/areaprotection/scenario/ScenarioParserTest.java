package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.junit.jupiter.api.Test;

/** The scenario line format: what it accepts, and one line naming file and line for what it does not. */
class ScenarioParserTest {
    /** 30 x 12, free but for a wall of 3 cells in the top-left corner. */
    static final GridMap SMALL = GridMap.fromRows("small.map", rows());

    static String[] rows() {
        String[] r = new String[12];
        for (int y = 0; y < 12; y++) {
            r[y] = (y == 0 ? "@@@" : "...") + ".".repeat(27);
        }
        return r;
    }

    static final String GOOD = String.join("\n",
            "# a comment",                                   // 1
            "attackers = 10",                                // 2
            "steps = 40",                                    // 3
            "seeds = 1..3 9",                                // 4
            "ratios = 1:1 1:2",                              // 5
            "strategies = greedy random",                    // 6
            "placements = overlap separated moving",         // 7
            "maps = small",                                  // 8
            "",                                              // 9
            "map.small.file = small.map",                    // 10
            "map.small.overlap.attackers = 0,0,4,4",         // 11
            "map.small.overlap.defenders = 0,0,4,4",         // 12
            "map.small.overlap.targets = 20,0,29,4",         // 13
            "map.small.separated.attackers = 0,0,4,4",       // 14
            "map.small.separated.defenders = 0,6,4,10",      // 15
            "map.small.separated.targets = 20,0,29,4",       // 16
            "map.small.moving.attackers = 0,0,4,4",          // 17
            "map.small.moving.defenders = 0,6,4,10",         // 18
            "map.small.moving.targets = 5,0,9,4",            // 19
            "sweep.moving.distances = 0..10/5",              // 20
            "sweep.moving.targets = 2,0",                    // 21
            "");

    static Scenario parse(String text) {
        return Scenario.parse("test.scenario", text, (path, where) -> {
            if (!path.equals("small.map")) {
                throw new InputException(where + ": map file " + path + " not found");
            }
            return SMALL;
        });
    }

    /** The message of the one-line error parsing {@code text} gives. */
    static String error(String text) {
        InputException e = assertThrows(InputException.class, () -> parse(text));
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        return e.getMessage();
    }

    static String replace(String line, String by) {
        assertTrue(GOOD.contains(line + "\n"), line);
        return GOOD.replace(line + "\n", by.isEmpty() ? "" : by + "\n");
    }

    @Test
    void parsesTheMatrixInOrder() {
        Scenario s = parse(GOOD);
        assertEquals("test", s.name());
        assertArrayEquals(new long[] {1, 2, 3, 9}, s.seeds());
        assertEquals(List.of("greedy", "random"), s.strategies());
        // map, then placement (a sweep's distances in order), then ratio
        List<String> cells = s.cells().stream().map(c -> c.placementLabel() + " " + c.ratio() + " " + c.defenders()).toList();
        assertEquals(List.of("overlap 1:1 10", "overlap 1:2 5", "separated 1:1 10", "separated 1:2 5",
                "moving@0 1:1 10", "moving@0 1:2 5", "moving@5 1:1 10", "moving@5 1:2 5",
                "moving@10 1:1 10", "moving@10 1:2 5"), cells);
        Cell far = s.cell("small", "moving@10", new Ratio(1, 2));
        assertEquals(new Rect(25, 0, 29, 4), far.areas().targets()); // moved 10 x (2,0)
        assertEquals(new Rect(0, 0, 4, 4), far.areas().attackers()); // not moved
        assertEquals("test.scenario:17", far.origin());
        assertEquals(4 * 10 * 2, s.runs());
    }

    @Test
    void unknownKey() {
        assertEquals("test.scenario:3:1: unknown key 'stpes' (keys: name, description, attackers, steps, seeds, ratios, "
                + "strategies, attacker-strategies, placements, maps, semantics, map.NAME.file, map.NAME.PLACEMENT.attackers|defenders|targets, "
                + "sweep.PLACEMENT.distances|attackers|defenders|targets, param.KEY)",
                error(replace("steps = 40", "stpes = 40")));
        assertTrue(error(GOOD + "map.small.overlap.attacker = 1,1,2,2\n").startsWith("test.scenario:22:1: unknown key"));
        assertTrue(error(GOOD + "param.no.such = 3\n").startsWith("test.scenario:22:7: unknown parameter no.such (known: bottleneck.borderBlocked, "));
        assertTrue(error(GOOD + "map.big.file = big.map\n").startsWith("test.scenario:22:1: map 'big' is not listed"));
    }

    @Test
    void missingRectangle() {
        assertEquals("test.scenario:10: missing rectangle map.small.separated.defenders = x0,y0,x1,y1 (map 'small', "
                + "placement 'separated')", error(replace("map.small.separated.defenders = 0,6,4,10", "")));
        assertEquals("test.scenario: missing line 'steps = ...'", error(replace("steps = 40", "")));
        assertTrue(error(replace("map.small.file = small.map", "")).startsWith("test.scenario:8: map 'small' has no line"));
    }

    @Test
    void rectangleOffTheMap() {
        assertEquals("test.scenario:13:29: rectangle 20,0,30,4 is off the map small.map (30 x 12: x in 0..29, y in 0..11)",
                error(replace("map.small.overlap.targets = 20,0,29,4", "map.small.overlap.targets = 20,0,30,4")));
        // moved off the map by a sweep: the line of the distances
        assertTrue(error(replace("sweep.moving.distances = 0..10/5", "sweep.moving.distances = 0..20/5"))
                .startsWith("test.scenario:20:26: at distance 15 the targets rectangle of map 'small' moves to 35,0,39,4, off the map"));
    }

    @Test
    void badNumbers() {
        assertEquals("test.scenario:2:13: 'ten' is not an integer", error(replace("attackers = 10", "attackers = ten")));
        assertEquals("test.scenario:14:37: 'x' is not an integer",
                error(replace("map.small.separated.attackers = 0,0,4,4", "map.small.separated.attackers = 0,0,x,4")));
        assertEquals("test.scenario:4:9: range '3..1': expected a..b or a..b/step with a <= b and step >= 1",
                error(replace("seeds = 1..3 9", "seeds = 3..1")));
        assertEquals("test.scenario:5:14: ratio 1:3 does not give a whole number of defenders for 10 attackers",
                error(replace("ratios = 1:1 1:2", "ratios = 1:1 1:3")));
        assertEquals("test.scenario:5:14: ratio '1-2': expected defenders:attackers such as 1:2",
                error(replace("ratios = 1:1 1:2", "ratios = 1:1 1-2")));
        assertTrue(error(replace("steps = 40", "steps = 0")).startsWith("test.scenario:3:9: steps must be a positive integer"));
        assertTrue(error(replace("map.small.overlap.targets = 20,0,29,4", "map.small.overlap.targets = 20,0,29"))
                .startsWith("test.scenario:13:29: expected a rectangle x0,y0,x1,y1"));
    }

    @Test
    void otherMistakes() {
        assertEquals("test.scenario:22:1: duplicate key 'steps' (first at line 3)", error(GOOD + "steps = 50\n"));
        assertEquals("test.scenario:22:1: expected 'key = value', found 'steps 50'", error(GOOD + "steps 50\n"));
        assertTrue(error(replace("map.small.overlap.defenders = 0,0,4,4", "map.small.overlap.defenders = 0,6,4,10"))
                .startsWith("test.scenario:12:31: placement 'overlap' needs the defenders' rectangle equal"));
        assertTrue(error(replace("map.small.separated.defenders = 0,6,4,10", "map.small.separated.defenders = 3,3,8,8"))
                .startsWith("test.scenario:15:33: placement 'separated' needs the defenders' rectangle disjoint"));
        assertTrue(error(replace("sweep.moving.distances = 0..10/5", "")).startsWith("test.scenario:20:1: sweep.moving.targets without"));
        assertEquals("test.scenario:10: map file other.map not found", error(replace("map.small.file = small.map", "map.small.file = other.map")));
    }

    @Test
    void rectangleThatCannotHoldItsAgentsNamesItsLine() {
        // the top-left 3 cells are walls: 0,0,2,3 has 9 free cells
        assertEquals("test.scenario:14:33: map 'small' placement 'separated': attackers' rectangle 0,0,2,3 has 9 free cells, "
                + "too few for 10 attackers",
                error(replace("map.small.separated.attackers = 0,0,4,4", "map.small.separated.attackers = 0,0,2,3")));
        // overlap: 10 attackers and 10 defenders in 25 cells fit, in 16 they do not
        assertEquals("test.scenario:12:31: map 'small' placement 'overlap': defenders' rectangle 0,1,3,4 has 16 free cells, "
                + "10 of which attackers may take, too few for 10 defenders",
                error(replace("map.small.overlap.attackers = 0,0,4,4", "map.small.overlap.attackers = 0,1,3,4")
                        .replace("map.small.overlap.defenders = 0,0,4,4", "map.small.overlap.defenders = 0,1,3,4")));
        // targets overlapping the start rectangles: worst case counted
        assertTrue(error(replace("map.small.overlap.targets = 20,0,29,4", "map.small.overlap.targets = 0,0,4,4"))
                .startsWith("test.scenario:13:29: map 'small' placement 'overlap': targets' rectangle 0,0,4,4 has 22 free cells, "
                        + "20 of which starts may take, too few for 10 targets"));
        // a sweep distance that pushes the targets onto the start rectangles
        String sweepBack = replace("sweep.moving.targets = 2,0", "sweep.moving.targets = -1,0")
                .replace("map.small.moving.targets = 5,0,9,4", "map.small.moving.targets = 5,0,7,4");
        assertEquals("test.scenario:19:28: map 'small' placement 'moving@5': targets' rectangle 0,0,2,4 has 12 free cells, "
                + "10 of which starts may take, too few for 10 targets", error(sweepBack));
    }

    @Test
    void ratioParsing() {
        assertEquals(new Ratio(1, 10), Ratio.parse("1:10", "--ratio"));
        assertEquals(10, new Ratio(1, 10).defendersFor(100));
        assertEquals(50, Ratio.parse(" 1:2 ", "--ratio").defendersFor(100));
        assertThrows(InputException.class, () -> Ratio.parse("0:1", "--ratio"));
        assertThrows(InputException.class, () -> Ratio.parse("1:", "--ratio"));
        assertThrows(IllegalArgumentException.class, () -> new Ratio(1, 3).defendersFor(100));
    }
}
