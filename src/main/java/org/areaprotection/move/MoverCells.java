package org.areaprotection.move;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * The per-cell arrays of one {@link LraStarMover}, kept in the map's {@link GridMap#scratch() scratch
 * pool} between runs so that a run costs what its agents do, not O(cells) of allocation.
 *
 * <p>Idle state, restored by the mover before it gives the object back: no cell has an occupant, no cell
 * is settled, no cell has a code. The stamped arrays ({@code claim}, A*'s records) are never cleared: their
 * stamps only grow across runs, so old marks can never match a new stamp. Before a stamp could overflow
 * its array is cleared and the stamp restarts.
 */
final class MoverCells {
    static final int NO_CELL = -1;
    /** The most phases one mover plays (enforced): the phase stamps restart only between runs. */
    static final int MAX_PHASES = 1 << 20;
    private static final int RESTART_STAMPS_AT = Integer.MAX_VALUE - MAX_PHASES;

    final AStar astar;
    final int[] occupant;      // cell -> agent standing there, or NO_CELL
    final boolean[] settled;   // cell -> holds an agent on its own goal
    final int[] claim;         // cell -> phase stamp of its claim
    /**
     * Cell -> what it blocks in A*, kept by the mover from the occupants, the settled cells and the current
     * repair's marks, so that a search reads one byte per cell instead of three arrays: {@link #BLOCKS_ATTACKERS}
     * (a defender there, or with avoidSettled a settled agent), {@link #BLOCKS_DEFENDERS}, {@link #MARKED}.
     * All zero when idle.
     */
    final byte[] planBlock;
    static final int BLOCKS_ATTACKERS = 1;
    static final int BLOCKS_DEFENDERS = 2;
    static final int MARKED = 4;
    private final int[] marked = new int[4];
    private int markedCount;
    int phaseStamp;
    // component labels, made on first use (only runs where searches keep failing need them)
    int[] component;
    int[] componentSize;
    int[] bfsQueue;

    MoverCells(GridMap map) {
        int cells = map.cells();
        astar = new AStar(map);
        occupant = new int[cells];
        Arrays.fill(occupant, NO_CELL);
        settled = new boolean[cells];
        claim = new int[cells];
        planBlock = new byte[cells];
    }

    /**
     * The map's idle arrays (or new ones) with the agents placed: their cells occupied, those on their
     * goals settled.
     *
     * @throws IllegalArgumentException if an agent starts off the map or on an obstacle, has an off-map
     *     goal, or shares its cell (the arrays are then left idle)
     */
    static MoverCells take(GridMap map, int[] cell, int[] goal) {
        for (int a = 0; a < cell.length; a++) {
            if (cell[a] < 0 || cell[a] >= map.cells() || !map.isPassable(cell[a])) {
                throw new IllegalArgumentException("agent " + a + " starts on a blocked or off-map cell " + cell[a]);
            }
            if (goal[a] < 0 || goal[a] >= map.cells()) {
                throw new IllegalArgumentException("agent " + a + " has an off-map goal " + goal[a]);
            }
        }
        MoverCells s = map.scratch().take(MoverCells.class, () -> new MoverCells(map));
        s.prepareStamps();
        for (int a = 0; a < cell.length; a++) {
            int c = cell[a];
            if (s.occupant[c] != NO_CELL) {
                int other = s.occupant[c];
                for (int b = 0; b < a; b++) {
                    s.occupant[cell[b]] = NO_CELL;
                }
                map.scratch().give(s);
                throw new IllegalArgumentException("agents " + other + " and " + a + " share cell " + map.format(c));
            }
            s.occupant[c] = a;
        }
        for (int a = 0; a < cell.length; a++) {
            s.settled[cell[a]] = cell[a] == goal[a];
        }
        return s;
    }

    /** Restores the idle state (agents at {@code cell} removed), keeps the stamps, and returns the arrays to the pool. */
    void giveBack(GridMap map, int[] cell, int lastPhaseStamp) {
        for (int c : cell) {
            occupant[c] = NO_CELL;
            settled[c] = false; // only agents' cells are ever settled
            planBlock[c] = 0; // and only they have codes once the last repair's marks are cleared
        }
        phaseStamp = lastPhaseStamp;
        map.scratch().give(this);
    }

    /** Local repair: gives the occupied 4-neighbours of {@code c} the {@link #MARKED} bit, until {@link #clearMarks}. */
    void markOccupiedAround(int c, GridMap map) {
        int w = map.width();
        int x = c % w;
        markIfOccupied(c - w, c >= w);
        markIfOccupied(c - 1, x > 0);
        markIfOccupied(c + 1, x < w - 1);
        markIfOccupied(c + w, c + w < map.cells());
    }

    private void markIfOccupied(int c, boolean inside) {
        if (inside && occupant[c] != NO_CELL) {
            planBlock[c] |= MARKED;
            marked[markedCount++] = c;
        }
    }

    /** Takes the {@link #MARKED} bit off the last repair's cells. */
    void clearMarks() {
        for (int i = 0; i < markedCount; i++) {
            planBlock[marked[i]] &= ~MARKED;
        }
        markedCount = 0;
    }

    /** Makes sure the next run's stamps cannot overflow (a run has at most {@link #MAX_PHASES} phases). */
    void prepareStamps() {
        if (phaseStamp > RESTART_STAMPS_AT) {
            Arrays.fill(claim, 0);
            phaseStamp = 0;
        }
    }

    /** Cell -> bits of {@link FailedRegions}' slots; all zero when idle (the mover clears what it set). Made on first use. */
    private int[] regionBits;

    int[] regionBits(int cells) {
        if (regionBits == null) {
            regionBits = new int[cells];
        }
        return regionBits;
    }

    void ensureLabels(int cells) {
        if (component == null) {
            component = new int[cells];
            componentSize = new int[cells];
            bfsQueue = new int[cells];
        }
    }
}
