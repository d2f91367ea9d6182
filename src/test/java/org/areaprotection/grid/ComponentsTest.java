package org.areaprotection.grid;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The labelling kernel: whole-map labels, and one component labelled on demand over stale entries. */
class ComponentsTest {
    private static final GridMap ROOMS = GridMap.fromRows("rooms",
            "...@....",
            "...@....",
            "@@@@.@@@",
            "........");

    @Test
    void labelNumbersComponentsByTheirLowestCell() {
        int[] component = new int[ROOMS.cells()];
        int[] size = new int[ROOMS.cells()];
        int n = Components.label(ROOMS, c -> c == 20, component, size, new int[ROOMS.cells()]); // (4,2) closed
        assertEquals(3, n);
        assertEquals(0, component[0]);
        assertEquals(1, component[4]);
        assertEquals(2, component[24]);
        assertEquals(-1, component[20]);
        assertEquals(6, size[0]);
        assertEquals(8, size[1]);
        assertEquals(8, size[2]);
    }

    @Test
    void labelFromLabelsOnlyTheSeedsComponentAndTreatsEntriesBelowTheBaseAsUnlabelled() {
        int cells = ROOMS.cells();
        int[] component = new int[cells];
        java.util.Arrays.fill(component, 41); // stale labels of an earlier labelling, all below the base 50
        int[] queue = new int[cells];
        assertEquals(17, Components.labelFrom(ROOMS, null, 24, 50, 50, component, queue)); // bottom row, door, top-right room
        assertEquals(50, component[4]);
        assertEquals(50, component[20]);
        assertEquals(41, component[0]); // the top-left room is not touched
        assertEquals(6, Components.labelFrom(ROOMS, null, 0, 51, 50, component, queue));
        assertEquals(51, component[9]);
        assertEquals(50, component[31]);
        // with the door closed, the top-right room is a component of its own
        assertEquals(8, Components.labelFrom(ROOMS, c -> c == 20, 5, 60, 60, component, queue));
        assertEquals(60, component[12]);
        assertEquals(50, component[24]);
    }
}
