package org.areaprotection.scenario;

/**
 * The orientations a square window of a map can be cut out in, shared by {@code MapMaker}'s crops and
 * {@code calibrate}'s window family so that a window chosen by the one is drawn the same by the other.
 * Orientation {@code t} in 0..7: {@code r0..r3} turn the window a quarter clockwise per step; {@code m0..m3}
 * mirror it left to right first, then turn it the same.
 */
public final class MapWindow {
    /** The 8 orientations' names, indexed by {@code t}. */
    public static final String[] TRANSFORMS = {"r0", "r1", "r2", "r3", "m0", "m1", "m2", "m3"};

    private MapWindow() {
    }

    /**
     * Which cell of the untransformed {@code size x size} window cell (x, y) of the window in orientation
     * {@code t} shows, as {@code v * size + u} (u the column, v the row). O(1), no allocation.
     *
     * @throws IllegalArgumentException for t outside 0..7 or (x, y) outside the window
     */
    public static int source(int x, int y, int size, int t) {
        if (t < 0 || t >= TRANSFORMS.length || x < 0 || y < 0 || x >= size || y >= size) {
            throw new IllegalArgumentException("cell " + x + "," + y + " of a " + size + "-cell window in orientation " + t);
        }
        // undo the quarter turns (clockwise: (u, v) -> (size-1-v, u)), then the mirror
        int u = x;
        int v = y;
        for (int k = 0; k < t % 4; k++) {
            int pu = v;
            int pv = size - 1 - u;
            u = pu;
            v = pv;
        }
        if (t >= 4) {
            u = size - 1 - u;
        }
        return v * size + u;
    }
}
