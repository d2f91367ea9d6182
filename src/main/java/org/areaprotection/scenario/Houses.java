package org.areaprotection.scenario;

import java.util.LinkedHashMap;
import java.util.Map;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;

/**
 * Variants of the house that {@code orthogonal-rooms} and {@code ruins} are drawn from, for calibrating
 * them: the same rooms and walls with doors of another width, intact, damaged as ruins or holed, and the
 * rooms a team's rectangle can be put in.
 */
public final class Houses {
    /** The door width of the committed maps. */
    public static final int DOOR_WIDTH = MapMaker.DOOR_WIDTH;
    /** The widest door drawn. */
    public static final int MAX_DOOR_WIDTH = MapMaker.MAX_DOOR_WIDTH;

    /** How the house's walls are damaged. */
    public enum Damage {
        /** straight walls, as orthogonal rooms */
        NONE,
        /** the ruins' damage: holes, pieces shifted out of line, fallen pieces, rubble */
        RUINS,
        /** the ruins' holes and the old places of its shifted pieces open, nothing shifted or fallen: more and wider gaps */
        HOLES
    }

    /**
     * Rectangles inside the house's rooms, by room letter (x0, y0, x1, y1 inclusive): A (the attackers' room
     * of the scenario), B and C along the top, D and E in the middle, F and G at the bottom, H the hall.
     * Rooms of 20 x 20 cells or more hold a 20 x 20 rectangle; the middle rooms (11 rows) and the hall (4
     * rows) hold 20 x 11 and 40 x 4 (at least 160 cells, room for 100 agents on every variant).
     */
    public static final Map<String, Rect> ROOMS;

    static {
        Map<String, Rect> r = new LinkedHashMap<>();
        r.put("A", new Rect(1, 1, 20, 20));
        r.put("B", new Rect(23, 1, 42, 20));
        r.put("C", new Rect(48, 1, 67, 20));
        r.put("D", new Rect(6, 27, 25, 37));
        r.put("E", new Rect(40, 27, 59, 37));
        r.put("F", new Rect(3, 40, 22, 59));
        r.put("G", new Rect(27, 40, 46, 59));
        r.put("H", new Rect(16, 22, 55, 25));
        ROOMS = java.util.Collections.unmodifiableMap(r);
    }

    private Houses() {
    }

    /**
     * The house with every door {@code doorWidth} cells wide, ruined or not; (3, false) is the committed
     * {@code orthogonal-rooms.map}, (3, true) {@code ruins.map}.
     *
     * @throws IllegalArgumentException for a width outside 1..{@link #MAX_DOOR_WIDTH}
     */
    public static GridMap map(String name, int doorWidth, boolean ruined) {
        return map(name, doorWidth, ruined ? Damage.RUINS : Damage.NONE);
    }

    /**
     * The house with every door {@code doorWidth} cells wide and the damage given; (3, RUINS) is the
     * committed {@code ruins.map}.
     *
     * @throws IllegalArgumentException for a width outside 1..{@link #MAX_DOOR_WIDTH}
     */
    public static GridMap map(String name, int doorWidth, Damage damage) {
        return GridMap.parse(name, MapMaker.house(doorWidth, damage));
    }
}
