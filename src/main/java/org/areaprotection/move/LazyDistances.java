package org.areaprotection.move;

import java.util.Arrays;
import java.util.Objects;
import org.areaprotection.grid.Components;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LongIntHeap;

/**
 * Exact obstacle-only distances to many goals, computed only where asked, within a memory budget:
 * the lazy counterpart of {@link DistanceFields#to(int)} for maps and goal counts where one full
 * {@code int[cells]} field per goal does not fit (a 1024 x 1024 map with 20,000 goals would need 80 GB).
 *
 * <p><b>Technique.</b> Reverse Resumable A* (Silver 2005). Each goal gets a {@linkplain #slot slot}
 * holding an A* search that runs backwards from the goal towards a reference cell (typically the
 * agent's start), with the Manhattan distance to that reference as heuristic. Manhattan distance is
 * consistent on a 4-connected unit-cost grid, so the g value of every closed cell is its exact distance
 * to the goal. {@link #distance(int, int)} answers from a closed cell at once; otherwise it resumes
 * that goal's search (pops and expands) until the cell is closed.
 *
 * <p><b>Guarantee.</b> {@code distance(slot(goal, ref), cell) == map.distances().to(goal)[cell]} for
 * every goal, reference and cell, in any order of queries, whatever the budget: blocked cells and cells
 * in another connected component than the goal give {@link DistanceFields#UNREACHABLE} without any
 * search (components are labelled once, at construction). The neighbour semantics are those of
 * {@link DistanceFields#bfs}: 4-connected, unit costs, passable cells only.
 *
 * <p><b>Complexity.</b> A query on a closed cell is a few array loads. A query that resumes costs
 * O(k log k) for the k cells it expands; over an object's life a goal never expands a cell twice unless
 * it was evicted. Construction is O(cells) time and keeps two {@code int[cells]} arrays (component
 * labels and the goal-to-slot table), independent of the number of goals.
 *
 * <p><b>Storage and memory bound.</b> No object per cell or node. Per goal: a block table (one int per
 * block of 32 consecutive cell indices, {@code cell >>> 5}; -1 = not allocated; short strips, so that the
 * compact regions a search reaches waste little of their blocks), covering only the
 * range of blocks the search has reached so that a short search on a large map has a short table; its
 * value blocks, in one int pool shared by all goals; and an open list (a binary heap of long keys and int
 * cells, grown by doubling; stale duplicates are skipped on pop instead of keeping a decrease-key index).
 * {@link #storedCells()} counts these in ints (4 bytes): 32 per block, the table length, 3 per heap
 * entry of capacity. Before taking more storage, the least recently used other goals are evicted whole
 * (blocks back to a free list, table and heap dropped) until the total fits
 * {@code budgetCells}. The goal being queried is never evicted: if it alone needs more than the budget it
 * keeps growing past it (after every other goal was evicted) rather than fail, and it is the first to be
 * evicted when another goal next needs storage. So after every call, {@code storedCells() <= budgetCells}
 * or a single goal is held. An evicted goal's search is rebuilt from scratch, with its first reference,
 * on its next query; since closed values are exact, <b>no result ever depends on eviction</b>, only the
 * work done. The pool array keeps its peak length (at most about the larger of the budget and one goal's
 * needs); freed blocks are reused.
 *
 * <p><b>Value encoding</b> (one int per cell in a block): {@code 0} = not seen yet; {@code g + 1 > 0} = on
 * the open list with tentative distance g; {@code ~g < 0} = closed with exact distance g.
 *
 * <p>Not thread-safe: one instance per simulation run.
 */
final class LazyDistances {
    static final int BLOCK_BITS = 5;
    static final int BLOCK = 1 << BLOCK_BITS;
    static final int BLOCK_MASK = BLOCK - 1;
    /** Ints of storage per open-list entry: a long key and an int cell. */
    static final int HEAP_ENTRY_INTS = 3;
    private static final int HEAP_INITIAL = 64;
    /** Blocks a new goal's table covers at first, around the goal's block. */
    private static final int TABLE_INITIAL = 16;
    /** Largest pool we grow to; offsets are ints. */
    private static final int MAX_POOL = Integer.MAX_VALUE - 16 - BLOCK;

    private final GridMap map;
    private final boolean[] passable;
    private final int width;
    private final int cells;
    private final int blocksPerTable;
    private final long budget;
    /** Connected component of each cell, -1 for blocked cells. */
    private final int[] component;
    /** Slot of each goal cell, -1 when the goal has none yet. */
    private final int[] slotOfGoal;

    // per slot, dense
    private int slotCount;
    private int[] goalOf = new int[16];
    private int[] referenceOf = new int[16];
    /**
     * Block table per slot, null when not resident. Entry 0 is the first block index covered, {@code base};
     * entry {@code 1 + b - base} is the pool offset of block b, -1 when not allocated. The table covers
     * only the range of blocks the search has reached (grown by doubling), not the whole map.
     */
    private int[][] tables = new int[16][];
    private LongIntHeap[] heaps = new LongIntHeap[16];
    private long[] lastUse = new long[16];
    /** Position of each slot in {@link #resident}, -1 when not resident. */
    private int[] residentPos = new int[16];

    // resident slots (those holding storage), for the LRU scan
    private int[] resident = new int[16];
    private int residentCount;

    // shared value pool and its free blocks
    private int[] pool = new int[16 * BLOCK];
    private int poolTop;
    private int[] freeBlocks = new int[16];
    private int freeCount;

    private long clock;
    private long stored;
    private long expansions;

    /**
     * @param map         the map; its passability is read once
     * @param budgetCells most ints of storage held over all goals (see the class comment), at least one
     *                    block ({@value #BLOCK})
     * @throws IllegalArgumentException if the budget is smaller than one block
     */
    LazyDistances(GridMap map, long budgetCells) {
        this.map = Objects.requireNonNull(map, "map");
        if (budgetCells < BLOCK) {
            throw new IllegalArgumentException("budgetCells must be at least one block (" + BLOCK + "), got " + budgetCells);
        }
        this.passable = map.passability();
        this.width = map.width();
        this.cells = map.cells();
        this.blocksPerTable = (cells + BLOCK_MASK) >>> BLOCK_BITS;
        this.budget = budgetCells;
        this.component = components(map);
        this.slotOfGoal = new int[cells];
        Arrays.fill(slotOfGoal, -1);
    }

    /**
     * The slot of {@code goal}, registering it on first use. The same goal always gets the same slot,
     * a dense handle (0, 1, 2, ... in order of registration) valid for this object's life. Registering
     * is O(1) and takes no storage; the search starts on the first {@link #distance} query.
     *
     * @param reference heuristic target of the goal's reverse search, used only the first time the goal is
     *                  seen (and again whenever its search is rebuilt after eviction); later values are
     *                  ignored. Any cell, blocked or not: it only steers the work, never the results.
     * @throws IllegalArgumentException if goal or reference is not a cell of the map
     */
    int slot(int goal, int reference) {
        if (goal < 0 || goal >= cells) {
            throw new IllegalArgumentException("goal " + goal + " is not a cell of " + map.name());
        }
        if (reference < 0 || reference >= cells) {
            throw new IllegalArgumentException("reference " + reference + " is not a cell of " + map.name());
        }
        int s = slotOfGoal[goal];
        if (s >= 0) {
            return s;
        }
        s = slotCount++;
        if (s == goalOf.length) {
            growSlots();
        }
        goalOf[s] = goal;
        referenceOf[s] = reference;
        residentPos[s] = -1;
        slotOfGoal[goal] = s;
        return s;
    }

    /**
     * The exact number of moves from {@code cell} to the goal of {@code slot}, equal to
     * {@code map.distances().to(goal)[cell]}; {@link DistanceFields#UNREACHABLE} for a blocked cell or
     * one the goal cannot be reached from. A few array loads when the cell is already closed; otherwise
     * resumes the goal's reverse search (which may evict other goals to stay within the budget).
     *
     * @throws IllegalArgumentException if slot was not returned by {@link #slot} or cell is not a cell of
     *                                  the map
     */
    int distance(int slot, int cell) {
        if (slot < 0 || slot >= slotCount) {
            throw badSlot(slot);
        }
        if (cell < 0 || cell >= cells) {
            throw badCell(cell);
        }
        lastUse[slot] = ++clock;
        int[] table = tables[slot];
        if (table != null) {
            int i = (cell >>> BLOCK_BITS) - table[0] + 1;
            if (i > 0 && i < table.length) {
                int off = table[i];
                if (off >= 0) {
                    int v = pool[off + (cell & BLOCK_MASK)];
                    if (v < 0) {
                        return ~v;
                    }
                }
            }
        }
        return resume(slot, cell);
    }

    /** Reverse-search cells expanded so far, over all goals, rebuilds included. */
    long expansions() {
        return expansions;
    }

    /** Ints of storage held now by all goals (blocks, block tables, open lists); see the class comment. */
    long storedCells() {
        return stored;
    }

    /** Number of goals holding storage now. */
    int residentGoals() {
        return residentCount;
    }

    /** True when the goal of {@code slot} holds storage now (was not evicted since its last query). */
    boolean isResident(int slot) {
        return tables[slot] != null;
    }

    /** {@link #storedCells()} recomputed from the arrays held, for tests of the accounting. */
    long recountStored() {
        long n = 0;
        for (int k = 0; k < residentCount; k++) {
            int s = resident[k];
            n += tables[s].length + (long) heaps[s].capacity() * HEAP_ENTRY_INTS;
            for (int i = 1; i < tables[s].length; i++) {
                if (tables[s][i] >= 0) {
                    n += BLOCK;
                }
            }
        }
        return n;
    }

    /** The slow path: the cell is not closed (or the goal holds no storage). */
    private int resume(int slot, int target) {
        int goal = goalOf[slot];
        if (!passable[target] || component[target] != component[goal]) {
            // blocked, or another component (a blocked goal has component -1, unlike any passable cell)
            return DistanceFields.UNREACHABLE;
        }
        if (tables[slot] == null) {
            start(slot, goal);
        }
        int ref = referenceOf[slot];
        int rx = ref % width;
        int ry = ref / width;
        LongIntHeap heap = heaps[slot];
        while (heap.size() > 0) {
            int c = heap.pop();
            int[] table = tables[slot]; // relax may have grown it
            int i = table[(c >>> BLOCK_BITS) - table[0] + 1] + (c & BLOCK_MASK); // pushed cells have blocks
            int v = pool[i];
            if (v < 0) {
                continue; // a stale duplicate of a cell closed earlier
            }
            int g = v - 1;
            pool[i] = ~g;
            expansions++;
            int ng = g + 1;
            int x = c % width;
            if (c >= width) {
                relax(slot, c - width, ng, rx, ry);
            }
            if (x > 0) {
                relax(slot, c - 1, ng, rx, ry);
            }
            if (x < width - 1) {
                relax(slot, c + 1, ng, rx, ry);
            }
            if (c + width < cells) {
                relax(slot, c + width, ng, rx, ry);
            }
            if (c == target) {
                return g;
            }
        }
        // Not reached: the target is in the goal's component, so it is closed before the open list empties.
        return DistanceFields.UNREACHABLE;
    }

    /** Offers {@code n} to the open list with distance {@code ng} unless it is blocked, closed or no better. */
    private void relax(int slot, int n, int ng, int rx, int ry) {
        if (!passable[n]) {
            return;
        }
        int b = n >>> BLOCK_BITS;
        int[] table = tables[slot];
        int t = b - table[0] + 1;
        int off = t > 0 && t < table.length ? table[t] : -1;
        if (off < 0) {
            off = attachBlock(slot, b);
        }
        int i = off + (n & BLOCK_MASK);
        int v = pool[i];
        if (v < 0 || (v != 0 && v - 1 <= ng)) {
            return;
        }
        pool[i] = ng + 1;
        int h = Math.abs(n % width - rx) + Math.abs(n / width - ry);
        push(slot, ((long) (ng + h) << 32) | h, n);
    }

    /** Creates the goal's search state: block table, open list holding the goal at distance 0. */
    private void start(int slot, int goal) {
        int span = Math.min(blocksPerTable, TABLE_INITIAL);
        long need = 1 + span + (long) HEAP_INITIAL * HEAP_ENTRY_INTS;
        makeRoom(need, slot);
        stored += need;
        int[] table = new int[1 + span];
        Arrays.fill(table, -1);
        int gb = goal >>> BLOCK_BITS;
        table[0] = Math.max(0, Math.min(gb - span / 2, blocksPerTable - span));
        tables[slot] = table;
        heaps[slot] = new LongIntHeap(HEAP_INITIAL);
        if (residentCount == resident.length) {
            resident = Arrays.copyOf(resident, residentCount * 2);
        }
        residentPos[slot] = residentCount;
        resident[residentCount++] = slot;
        int off = attachBlock(slot, gb); // first: it may replace the pool array
        pool[off + (goal & BLOCK_MASK)] = 1; // open, g = 0
        int ref = referenceOf[slot];
        int h = map.manhattan(goal, ref);
        push(slot, ((long) h << 32) | h, goal);
    }

    /**
     * Gives {@code slot} a fresh block for block index {@code b} (not allocated yet), first widening its
     * table when b lies outside it; returns the block's pool offset.
     */
    private int attachBlock(int slot, int b) {
        int[] table = tables[slot];
        int base = table[0];
        int end = base + table.length - 1;
        if (b < base || b >= end) {
            int lo = Math.min(base, b);
            int hi = Math.max(end, b + 1);
            int len = Math.min(blocksPerTable, Math.max(hi - lo, 2 * (end - base)));
            if (b < base) {
                lo = Math.max(0, hi - len);
            } else {
                lo = Math.min(blocksPerTable, lo + len) - len;
            }
            makeRoom(len + 1 - table.length, slot);
            stored += len + 1 - table.length;
            int[] wider = new int[1 + len];
            Arrays.fill(wider, -1);
            wider[0] = lo;
            System.arraycopy(table, 1, wider, 1 + base - lo, table.length - 1);
            tables[slot] = wider;
            table = wider;
        }
        int off = allocateBlock(slot);
        table[1 + b - table[0]] = off;
        return off;
    }

    /** A zeroed block of the pool for {@code slot}, evicting other goals first if the budget requires. */
    private int allocateBlock(int slot) {
        makeRoom(BLOCK, slot);
        int off;
        if (freeCount > 0) {
            off = freeBlocks[--freeCount];
            Arrays.fill(pool, off, off + BLOCK, 0);
        } else {
            if (poolTop + BLOCK > pool.length) {
                growPool(slot);
            }
            if (freeCount > 0) { // growPool could only make room by evicting
                off = freeBlocks[--freeCount];
                Arrays.fill(pool, off, off + BLOCK, 0);
            } else {
                off = poolTop;
                poolTop += BLOCK;
            }
        }
        stored += BLOCK;
        return off;
    }

    private void growPool(int slot) {
        long want = Math.max((long) pool.length + BLOCK, (long) pool.length + (pool.length >> 1));
        if (want > MAX_POOL) {
            want = MAX_POOL - (MAX_POOL & BLOCK_MASK);
        }
        if (want < (long) poolTop + BLOCK) {
            // the pool cannot grow: free blocks held by other goals, or give up
            while (freeCount == 0 && evictOldest(slot)) {
                // evicted one
            }
            if (freeCount == 0) {
                throw new IllegalStateException("distance storage for one goal exceeds " + MAX_POOL + " ints");
            }
            return;
        }
        pool = Arrays.copyOf(pool, (int) want);
    }

    /**
     * Evicts least recently used goals other than {@code keep} until {@code ints} more fit the budget,
     * or none is left; the caller then takes the storage and counts it in {@link #stored}.
     */
    private void makeRoom(long ints, int keep) {
        while (stored + ints > budget && evictOldest(keep)) {
            // evicted one
        }
    }

    /** Evicts the least recently used resident goal other than {@code keep}; false if there is none. */
    private boolean evictOldest(int keep) {
        int victim = -1;
        long oldest = Long.MAX_VALUE;
        for (int k = 0; k < residentCount; k++) {
            int s = resident[k];
            if (s != keep && lastUse[s] < oldest) {
                oldest = lastUse[s];
                victim = s;
            }
        }
        if (victim < 0) {
            return false;
        }
        evict(victim);
        return true;
    }

    private void evict(int slot) {
        int[] table = tables[slot];
        for (int i = 1; i < table.length; i++) {
            int off = table[i];
            if (off >= 0) {
                if (freeCount == freeBlocks.length) {
                    freeBlocks = Arrays.copyOf(freeBlocks, freeCount * 2);
                }
                freeBlocks[freeCount++] = off;
                stored -= BLOCK;
            }
        }
        stored -= table.length;
        stored -= (long) heaps[slot].capacity() * HEAP_ENTRY_INTS;
        tables[slot] = null;
        heaps[slot] = null;
        int pos = residentPos[slot];
        int last = resident[--residentCount];
        resident[pos] = last;
        residentPos[last] = pos;
        residentPos[slot] = -1;
    }

    /** Adds to the slot's open list, counting the room it grows into against the budget. */
    private void push(int slot, long key, int cell) {
        LongIntHeap heap = heaps[slot];
        int n = heap.size();
        if (n == heap.capacity()) {
            makeRoom((long) n * HEAP_ENTRY_INTS, slot);
            stored += (long) n * HEAP_ENTRY_INTS;
        }
        heap.push(key, cell);
    }

    private void growSlots() {
        int n = goalOf.length * 2;
        goalOf = Arrays.copyOf(goalOf, n);
        referenceOf = Arrays.copyOf(referenceOf, n);
        tables = Arrays.copyOf(tables, n);
        heaps = Arrays.copyOf(heaps, n);
        lastUse = Arrays.copyOf(lastUse, n);
        residentPos = Arrays.copyOf(residentPos, n);
    }

    private IllegalArgumentException badSlot(int slot) {
        return new IllegalArgumentException("slot " + slot + " was not returned by slot() (" + slotCount + " slots)");
    }

    private IllegalArgumentException badCell(int cell) {
        return new IllegalArgumentException("cell " + cell + " is not a cell of " + map.name());
    }

    /** Connected components of the passable cells (same neighbours as BFS); -1 for blocked cells. */
    private static int[] components(GridMap map) {
        int[] comp = new int[map.cells()];
        Components.label(map, null, comp, null, new int[map.cells()]);
        return comp;
    }
}
