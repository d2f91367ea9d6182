package org.areaprotection.move;

import org.areaprotection.grid.DistanceField;

/**
 * What one {@link AStar} search is asked: from where to where, with which heuristic, around what. The
 * mover keeps one request and rewrites its fields for each search, so searching allocates nothing.
 *
 * <p>A cell is blocked when statically blocked, when {@code occupant[c]} lies in
 * {@code [blockLo, blockHi)} or when {@code extra != null && extra[c] == extraStamp}; or, when {@code codes}
 * is set, when {@code (codes[c] & codeMask) != 0} (the mover's per-cell codes, {@link MoverCells#planBlock}:
 * its opponents, settled cells and a local repair's marks in one array read per cell). The heuristic is {@code field} (with {@code withManhattan} when
 * it is a set's field) or, when {@code field} is null, {@code lazy} at {@code slot}.
 */
final class SearchRequest {
    int start;
    int goal;
    DistanceField field;
    boolean withManhattan;
    LazyDistances lazy;
    int slot = -1;
    int[] occupant;
    int blockLo;
    int blockHi;
    int[] extra;
    int extraStamp;
    byte[] codes;
    int codeMask;

    SearchRequest between(int from, int to) {
        this.start = from;
        this.goal = to;
        return this;
    }

    /** The goal's exact field, or (with {@code manhattan}) a field of a set of cells containing the goal. */
    SearchRequest field(DistanceField f, boolean manhattan) {
        this.field = f;
        this.withManhattan = manhattan;
        this.lazy = null;
        this.slot = -1;
        return this;
    }

    /** The exact distances computed lazily, the goal at {@code goalSlot}. */
    SearchRequest lazy(LazyDistances distances, int goalSlot) {
        this.field = null;
        this.withManhattan = false;
        this.lazy = distances;
        this.slot = goalSlot;
        return this;
    }

    /** Agents {@code [lo, hi)} block, and nothing else beyond the map. */
    SearchRequest blocking(int[] occupantOfCell, int lo, int hi) {
        this.occupant = occupantOfCell;
        this.blockLo = lo;
        this.blockHi = hi;
        this.extra = null;
        this.extraStamp = 0;
        this.codes = null;
        return this;
    }

    /** The cells whose code has a bit of {@code mask} block, and nothing else beyond the map. */
    SearchRequest blockingCoded(byte[] codesOfCell, int mask) {
        blocking(null, 0, 0);
        this.codes = codesOfCell;
        this.codeMask = mask;
        return this;
    }

    /** Also the cells whose mark equals {@code stamp}. */
    SearchRequest alsoMarked(int[] marks, int stamp) {
        this.extra = marks;
        this.extraStamp = stamp;
        return this;
    }
}
