package org.areaprotection.attack;

import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Placement;

/** Maps for the attacker tests: two rooms joined by two doors, for crowded runs, and random ones. */
final class Maps {
    static final GridMap ROOMS = rooms();
    static final Placement PLACEMENT = new Placement(new Rect(0, 0, 29, 7), new Rect(0, 13, 29, 16), new Rect(0, 17, 29, 24));

    private Maps() {
    }

    /** A w x h map, each cell an obstacle with probability {@code density}. */
    static GridMap random(java.util.SplittableRandom rng, int w, int h, double density) {
        boolean[] passable = new boolean[w * h];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextDouble() >= density;
        }
        return new GridMap("random", w, h, passable);
    }

    /** A passable cell of {@code map} drawn at random. */
    static int randomFree(GridMap map, java.util.SplittableRandom rng) {
        while (true) {
            int c = rng.nextInt(map.cells());
            if (map.isPassable(c)) {
                return c;
            }
        }
    }

    private static GridMap rooms() {
        String[] rows = new String[25];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y == 12 ? "@".repeat(5) + ".." + "@".repeat(16) + ".." + "@".repeat(5) : ".".repeat(30);
        }
        return GridMap.fromRows("two-doors", rows);
    }
}
