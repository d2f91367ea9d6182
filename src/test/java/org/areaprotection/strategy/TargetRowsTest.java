package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** Multi-stage's per-cell rows of target distances: the fields' values, unreachable above all, bounded. */
class TargetRowsTest {

    @Test
    void rowsHoldTheFieldsDistancesAndUnreachableAboveThem() {
        GridMap map = GridMap.fromRows("walled",
                "@@@@@@@",
                "@...@.@",
                "@...@.@",
                "@@@@@@@");
        int[] targets = {map.cell(1, 1), map.cell(3, 2), map.cell(5, 1)};
        TargetDistances fields = TargetDistances.of(map, targets, Long.MAX_VALUE);
        TargetRows rows = new TargetRows(map, fields, targets.length);
        for (int c = 0; c < map.cells(); c++) {
            if (!map.isPassable(c)) {
                continue;
            }
            int at = rows.row(c);
            assertEquals(at, rows.row(c), "a row is copied once");
            for (int j = 0; j < targets.length; j++) {
                int d = fields.at(j, c);
                int expected = d == Integer.MAX_VALUE ? Character.MAX_VALUE : d;
                assertEquals(expected, rows.rows()[at + j], "cell " + map.format(c) + " target " + j);
            }
        }
        // (5,1) is cut off from the left room: its row says farther than any distance there
        int right = rows.row(map.cell(5, 2));
        assertEquals(Character.MAX_VALUE, rows.rows()[right]);
        assertEquals(1, rows.rows()[right + 2]);
    }

    @Test
    void beyondTheBudgetCellsGetNoRow() {
        GridMap map = GridMap.fromRows("open", "....", "....");
        int targets = TargetRows.MAX_CHARS / 2;
        TargetDistances stub = new TargetDistances() {
            @Override
            public int at(int j, int cell) {
                return (j + cell) % 7;
            }

            @Override
            public boolean exact() {
                return true;
            }
        };
        TargetRows rows = new TargetRows(map, stub, targets);
        int first = rows.row(0);
        int second = rows.row(5);
        assertEquals(-1, rows.row(6), "the budget holds two rows of this many targets");
        assertEquals(first, rows.row(0));
        char[] r = rows.rows();
        assertSame(r, rows.rows());
        assertEquals(5 % 7, r[second]);
        assertEquals((targets - 1 + 5) % 7, r[second + targets - 1]);
    }

    @Test
    void badArgumentsAreRejected() {
        GridMap map = GridMap.fromRows("open", "..");
        TargetDistances fields = TargetDistances.of(map, new int[] {0}, Long.MAX_VALUE);
        assertThrows(IllegalArgumentException.class, () -> new TargetRows(map, fields, 0));
        boolean[] pass = new boolean[70_000];
        java.util.Arrays.fill(pass, true);
        GridMap big = new GridMap("big", 70_000, 1, pass);
        assertThrows(IllegalArgumentException.class, () -> new TargetRows(big, fields, 1));
    }
}
