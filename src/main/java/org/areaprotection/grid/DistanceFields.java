package org.areaprotection.grid;

import java.lang.ref.SoftReference;
import java.util.Arrays;
import java.util.concurrent.atomic.AtomicReferenceArray;

/**
 * Exact obstacle-only distances to a goal, one BFS field per goal cell, computed on first use and kept.
 *
 * <p>A field is an {@code int[cells]} with the number of moves from each cell to the goal, or
 * {@link #UNREACHABLE}. It is both the exact heuristic of A* (admissible and consistent, since agents
 * only ever add obstacles) and the shortest-path metric the strategies use. Computing one costs
 * O(cells); every later lookup costs an array load. Thread-safe: two threads asking for the same new
 * field may both compute it, and both get equal arrays. Fields are held softly: under memory pressure
 * the JVM may drop some, and they are computed again when asked for, identical, so long sweeps over
 * many targets on large maps do not run out of memory and no result depends on what is cached.
 *
 * <p>Fields are never modified after publication: callers read them through {@link DistanceField} views,
 * or get copies from {@link #to}.
 */
public final class DistanceFields {
    /** Distance of a cell from which the goal cannot be reached (or that is blocked). */
    public static final int UNREACHABLE = Integer.MAX_VALUE;

    /** Per-thread BFS queue, reused so that computing a field allocates only the field itself. */
    private static final ThreadLocal<int[]> SCRATCH = ThreadLocal.withInitial(() -> new int[0]);

    private final GridMap map;
    private final AtomicReferenceArray<SoftReference<int[]>> byGoal;

    DistanceFields(GridMap map) {
        this.map = map;
        this.byGoal = new AtomicReferenceArray<>(map.cells());
    }

    /**
     * A copy of the distance field towards {@code goal}, the caller's to change: O(cells). Loops that
     * only read use {@link #field}.
     *
     * @throws IllegalArgumentException if goal is not a cell of the map
     */
    public int[] to(int goal) {
        return cached(goal).clone();
    }

    /**
     * The distance field towards {@code goal}, read-only. O(cells) the first time for each goal, O(1) after.
     *
     * @throws IllegalArgumentException if goal is not a cell of the map
     */
    public DistanceField field(int goal) {
        return new DistanceField(cached(goal));
    }

    private int[] cached(int goal) {
        if (goal < 0 || goal >= map.cells()) {
            throw new IllegalArgumentException("goal " + goal + " is not a cell of " + map.name());
        }
        SoftReference<int[]> ref = byGoal.get(goal);
        int[] field = ref == null ? null : ref.get();
        if (field == null) {
            int[] queue = SCRATCH.get();
            if (queue.length < map.cells()) {
                queue = new int[map.cells()];
                SCRATCH.set(queue);
            }
            field = bfs(map, goal, new int[map.cells()], queue);
            byGoal.set(goal, new SoftReference<>(field));
        }
        return field;
    }

    /** Multi-source fields by their sorted source set; a few, held softly like the per-goal ones. */
    private final java.util.Map<SourceSet, SoftReference<int[]>> bySources =
            java.util.Collections.synchronizedMap(new java.util.LinkedHashMap<>(16, 0.75f, true) {
                private static final long serialVersionUID = 1L;

                @Override
                protected boolean removeEldestEntry(java.util.Map.Entry<SourceSet, SoftReference<int[]>> eldest) {
                    return size() > MAX_SOURCE_SETS;
                }
            });
    private static final int MAX_SOURCE_SETS = 32;

    /** A set of source cells, compared by content (sorted, duplicates kept as given). */
    private record SourceSet(int[] cells) {
        @Override
        public boolean equals(Object o) {
            return o instanceof SourceSet other && Arrays.equals(cells, other.cells);
        }

        @Override
        public int hashCode() {
            return Arrays.hashCode(cells);
        }
    }

    /**
     * The distance from each cell to the nearest of {@code sources} (multi-source BFS), read-only, cached
     * by the set of sources: runs on the same map with the same goals share it. O(cells) the first time.
     */
    public DistanceField nearest(int[] sources) {
        int[] key = sources.clone();
        Arrays.sort(key);
        SourceSet set = new SourceSet(key);
        SoftReference<int[]> ref = bySources.get(set);
        int[] field = ref == null ? null : ref.get();
        if (field == null) {
            field = bfs(map, key, new int[map.cells()], new int[map.cells()]);
            bySources.put(set, new SoftReference<>(field));
        }
        return new DistanceField(field);
    }

    /** Number of per-goal fields held now (a strategy's memory footprint, for tests and benchmarks). O(cells). */
    public int cachedCount() {
        int n = 0;
        for (int i = 0; i < byGoal.length(); i++) {
            SoftReference<int[]> ref = byGoal.get(i);
            if (ref != null && ref.get() != null) {
                n++;
            }
        }
        return n;
    }

    /** Shortest-path distance between two cells on the static map, or {@link #UNREACHABLE}. */
    public int between(int from, int goal) {
        return cached(goal)[from];
    }

    /**
     * Plain BFS from {@code source} over passable cells into {@code dist} (filled, returned), with
     * {@code queue} as scratch of at least {@code cells} entries. Not cached: for callers that need a
     * one-off field, e.g. a multi-source start, use the overload.
     */
    public static int[] bfs(GridMap map, int source, int[] dist, int[] queue) {
        return bfs(map, new int[] {source}, dist, queue);
    }

    /**
     * Multi-source BFS: the distance from each cell to the nearest of {@code sources} into {@code dist}
     * (every entry filled, returned); sources that are blocked are ignored, duplicates count once.
     * {@code queue} is scratch of at least {@code cells} entries whose contents afterwards are unspecified.
     * O(cells).
     *
     * <p>The search runs on the map's padded copy (see {@link #padded}): a wall border around the grid
     * lets each cell test its four neighbours without bounds checks, and walls, visited and unvisited cells
     * are told apart by one load of the working array. The distances are those of any BFS, whatever the
     * order of visits.
     *
     * @throws ArrayIndexOutOfBoundsException if a source is not a cell of the map or an array is too short
     */
    public static int[] bfs(GridMap map, int[] sources, int[] dist, int[] queue) {
        int w = map.width();
        int pw = w + 2;
        int[] template = map.distances().padded();
        int size = template.length;
        SoftReference<int[]> held = PADDED_SCRATCH.get();
        int[] work = held == null ? null : held.get();
        if (work == null || work.length < size) {
            work = new int[size];
            PADDED_SCRATCH.set(new SoftReference<>(work));
        }
        System.arraycopy(template, 0, work, 0, size);
        int head = 0;
        int tail = 0;
        for (int s : sources) {
            if (map.isPassable(s)) {
                int p = s + (s / w) * 2 + pw + 1;
                if (work[p] != 0) {
                    work[p] = 0;
                    queue[tail++] = p;
                }
            }
        }
        // Same neighbour order as the unpadded loop it replaced: up, left, right, down.
        while (head < tail) {
            int c = queue[head++];
            int nd = work[c] + 1;
            if (work[c - pw] == UNREACHABLE) {
                work[c - pw] = nd;
                queue[tail++] = c - pw;
            }
            if (work[c - 1] == UNREACHABLE) {
                work[c - 1] = nd;
                queue[tail++] = c - 1;
            }
            if (work[c + 1] == UNREACHABLE) {
                work[c + 1] = nd;
                queue[tail++] = c + 1;
            }
            if (work[c + pw] == UNREACHABLE) {
                work[c + pw] = nd;
                queue[tail++] = c + pw;
            }
        }
        // Walls hold WALL (-1), whose low 31 bits are UNREACHABLE; distances and UNREACHABLE keep theirs.
        int h = map.height();
        for (int y = 0, c = 0, p = pw + 1; y < h; y++, c += w, p += pw) {
            for (int x = 0; x < w; x++) {
                dist[c + x] = work[p + x] & UNREACHABLE;
            }
        }
        if (dist.length > h * w) {
            Arrays.fill(dist, h * w, dist.length, UNREACHABLE);
        }
        return dist;
    }

    /** Value of a blocked cell in the padded template; never equal to UNREACHABLE or to a distance. */
    private static final int WALL = -1;

    /**
     * Per-thread padded working array of {@link #bfs}, reused across calls and maps. Held softly, like the
     * template, so that on a map near the heap's limit (2000 x 2000: 16 MB each) the JVM may take both back.
     */
    private static final ThreadLocal<SoftReference<int[]>> PADDED_SCRATCH = new ThreadLocal<>();

    /** The map's padded template, built on first use and held softly; racing threads build equal arrays. */
    private volatile SoftReference<int[]> padded;

    /**
     * The map framed by a border of walls, {@code (width + 2) * (height + 2)} entries, row-major: cell
     * {@code (x, y)} is entry {@code (y + 1) * (width + 2) + x + 1}; {@link #UNREACHABLE} for a passable
     * cell, {@link #WALL} for a blocked one or the border. Never modified after publication. O(cells) the first
     * time (and again if the JVM has taken it back), O(1) after.
     */
    int[] padded() {
        SoftReference<int[]> ref = padded;
        int[] t = ref == null ? null : ref.get();
        if (t == null) {
            int w = map.width();
            int h = map.height();
            int pw = w + 2;
            t = new int[pw * (h + 2)];
            Arrays.fill(t, WALL);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    if (map.isPassable(y * w + x)) {
                        t[(y + 1) * pw + x + 1] = UNREACHABLE;
                    }
                }
            }
            padded = new SoftReference<>(t);
        }
        return t;
    }
}
