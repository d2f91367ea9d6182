package org.areaprotection.grid;

import java.util.Objects;

/**
 * A breadth-first search from one cell (or several at once) that hands out its cells one distance layer at a time and can be
 * stopped at any layer: the kernel for "the nearest X from here" questions that must not cost a whole
 * distance field (16 MB on a 2000 x 2000 map) per question.
 *
 * <p>{@link #start} begins a search; after it, layer 0 is the source alone. Each {@link #nextLayer}
 * replaces the current layer by the cells one move further (4-neighbours over passable cells, as
 * {@link DistanceFields}, so {@link #distance()} is the same shortest-path distance the fields give, in
 * both directions: moves are symmetric). Within a layer the cells come in discovery order, not sorted.
 *
 * <p>Costs: a search costs O(cells it reaches), nothing per cell of the map: the next search clears
 * only the marks of the previous one. The marks are one bit per cell, set for blocked cells too, so the
 * inner loop reads a bit set of cells / 8 bytes (500 kB on a 2000 x 2000 map, cache-sized) instead of
 * two per-cell arrays. Memory: an int queue of {@code cells} entries with the cells' columns beside them
 * (so that the inner loop needs no division), and the bit set, allocated once;
 * reuse one object for many searches (it may be kept in the map's {@link ScratchPool}: any object is
 * idle between searches). Not thread-safe.
 */
public final class LayeredBfs {
    private final GridMap map;
    private final long[] closed; // bit per cell: blocked, or reached by the current search
    private final int[] queue; // the current search's cells, layer after layer
    private final int[] column; // column of each queue entry: no division per cell in the inner loop
    private int layerStart;
    private int layerEnd;
    private int distance;

    public LayeredBfs(GridMap map) {
        this.map = Objects.requireNonNull(map, "map");
        this.closed = new long[(map.cells() + 63) >>> 6];
        this.queue = new int[map.cells()];
        this.column = new int[map.cells()];
        for (int c = 0; c < map.cells(); c++) {
            if (!map.isPassable(c)) {
                closed[c >>> 6] |= 1L << c;
            }
        }
    }

    /** The map searched. */
    public GridMap map() {
        return map;
    }

    /**
     * Begins a search from {@code source}; layer 0 is {@code source} when it is passable, else empty (and
     * the search is exhausted at once). O(cells the previous search reached).
     *
     * @throws IllegalArgumentException if source is not a cell of the map
     */
    public void start(int source) {
        checkCell(source);
        clear();
        addSource(source);
    }

    /**
     * Begins a search from every cell of {@code sources} at once (a multi-source search: {@link #distance()}
     * is then the distance to the nearest source); layer 0 is the passable sources, each once, in the
     * order given. O(sources + cells the previous search reached).
     *
     * @throws IllegalArgumentException if a source is not a cell of the map (nothing is changed then)
     */
    public void start(int[] sources) {
        for (int source : sources) {
            checkCell(source);
        }
        clear();
        for (int source : sources) {
            addSource(source);
        }
    }

    private void checkCell(int source) {
        if (source < 0 || source >= map.cells()) {
            throw new IllegalArgumentException("source " + source + " is not a cell of " + map.name());
        }
    }

    /** Forgets the previous search: O(cells it reached). */
    private void clear() {
        for (int i = 0; i < layerEnd; i++) { // every cell the previous search reached is passable
            int c = queue[i];
            closed[c >>> 6] &= ~(1L << c);
        }
        distance = 0;
        layerStart = 0;
        layerEnd = 0;
    }

    /** Puts a passable source not yet in layer 0 into it. */
    private void addSource(int source) {
        long bit = 1L << source;
        if ((closed[source >>> 6] & bit) == 0) { // blocked cells are closed from the start
            closed[source >>> 6] |= bit;
            column[layerEnd] = map.x(source);
            queue[layerEnd++] = source;
        }
    }

    /** The distance of the current layer's cells from the source. */
    public int distance() {
        return distance;
    }

    /** Number of cells in the current layer; 0 once the search has run out of cells. */
    public int layerSize() {
        return layerEnd - layerStart;
    }

    /** The i-th cell of the current layer, {@code 0 <= i < layerSize()}. */
    public int layerCell(int i) {
        if (i < 0 || i >= layerEnd - layerStart) {
            throw new IndexOutOfBoundsException("cell " + i + " of a layer of " + (layerEnd - layerStart));
        }
        return queue[layerStart + i];
    }

    /** The number of cells the current search has reached so far, all layers up to the current one. */
    public int reachedCount() {
        return layerEnd;
    }

    /** The i-th cell the current search reached, in order of distance, {@code 0 <= i < reachedCount()}. */
    public int reachedCell(int i) {
        if (i < 0 || i >= layerEnd) {
            throw new IndexOutOfBoundsException("cell " + i + " of " + layerEnd + " reached");
        }
        return queue[i];
    }

    /**
     * Moves to the next layer. O(cells of the current layer).
     *
     * @return false (and an empty layer) when no cell is further away: the source's component is exhausted
     */
    public boolean nextLayer() {
        if (layerStart == layerEnd) {
            return false;
        }
        int w = map.width();
        int cells = map.cells();
        int tail = layerEnd;
        for (int i = layerStart; i < layerEnd; i++) {
            int c = queue[i];
            int x = column[i];
            if (c >= w) {
                tail = visit(c - w, x, tail);
            }
            if (x > 0) {
                tail = visit(c - 1, x - 1, tail);
            }
            if (x < w - 1) {
                tail = visit(c + 1, x + 1, tail);
            }
            if (c + w < cells) {
                tail = visit(c + w, x, tail);
            }
        }
        layerStart = layerEnd;
        layerEnd = tail;
        distance++;
        return layerStart < layerEnd;
    }

    private int visit(int c, int x, int tail) {
        long bit = 1L << c;
        int word = c >>> 6;
        if ((closed[word] & bit) == 0) {
            closed[word] |= bit;
            column[tail] = x;
            queue[tail++] = c;
        }
        return tail;
    }
}
