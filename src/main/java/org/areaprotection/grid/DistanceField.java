package org.areaprotection.grid;

/**
 * A read-only view of one BFS distance field (see {@link DistanceFields}): the number of moves from each
 * cell to the field's goal (or the nearest of its sources), or {@link DistanceFields#UNREACHABLE}. The
 * view shares the cached array without exposing it, so search loops read it at the cost of an array
 * load and no caller can change what later queries see.
 */
public final class DistanceField {
    private final int[] dist;

    DistanceField(int[] dist) {
        this.dist = dist;
    }

    /** The distance from {@code cell} to the goal; O(1), unchecked beyond the array bounds. */
    public int at(int cell) {
        return dist[cell];
    }

    /** The number of cells (the map's). */
    public int cells() {
        return dist.length;
    }

    /** A copy of the whole field, the caller's to change. O(cells). */
    public int[] toArray() {
        return dist.clone();
    }
}
