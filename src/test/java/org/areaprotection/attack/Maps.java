package org.areaprotection.attack;

import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Placement;

/** Two rooms joined by two doors, for crowded runs in the attacker tests. */
final class Maps {
    static final GridMap ROOMS = rooms();
    static final Placement PLACEMENT = new Placement(new Rect(0, 0, 29, 7), new Rect(0, 13, 29, 16), new Rect(0, 17, 29, 24));

    private Maps() {
    }

    private static GridMap rooms() {
        String[] rows = new String[25];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y == 12 ? "@".repeat(5) + ".." + "@".repeat(16) + ".." + "@".repeat(5) : ".".repeat(30);
        }
        return GridMap.fromRows("two-doors", rows);
    }
}
