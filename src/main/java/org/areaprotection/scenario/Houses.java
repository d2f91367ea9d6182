package org.areaprotection.scenario;

import org.areaprotection.grid.GridMap;

/**
 * Variants of the house that {@code orthogonal-rooms} and {@code ruins} are drawn from, for calibrating
 * them: the same rooms and walls with doors of another width, intact or damaged as ruins.
 */
public final class Houses {
    /** The door width of the committed maps. */
    public static final int DOOR_WIDTH = MapMaker.DOOR_WIDTH;
    /** The widest door drawn. */
    public static final int MAX_DOOR_WIDTH = MapMaker.MAX_DOOR_WIDTH;

    private Houses() {
    }

    /**
     * The house with every door {@code doorWidth} cells wide, ruined or not; (3, false) is the committed
     * {@code orthogonal-rooms.map}, (3, true) {@code ruins.map}.
     *
     * @throws IllegalArgumentException for a width outside 1..{@link #MAX_DOOR_WIDTH}
     */
    public static GridMap map(String name, int doorWidth, boolean ruined) {
        return GridMap.parse(name, MapMaker.house(doorWidth, ruined));
    }
}
