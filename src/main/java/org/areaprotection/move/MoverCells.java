package org.areaprotection.move;

import java.util.Arrays;
import org.areaprotection.grid.GridMap;

/**
 * The per-cell arrays of one {@link LraStarMover}, kept in the map's {@link GridMap#scratch() scratch
 * pool} between runs so that a run costs what its agents do, not O(cells) of allocation.
 *
 * <p>Idle state, restored by the mover before it gives the object back: no cell has an occupant, no cell
 * is settled. The stamped arrays ({@code claim}, {@code repairMark}, A*'s records) are never cleared: their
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
    final int[] repairMark;    // cell -> repair stamp
    int phaseStamp;
    int repairStamp;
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
        repairMark = new int[cells];
    }

    /** Makes sure the next run's stamps cannot overflow (a run has at most {@link #MAX_PHASES} phases). */
    void prepareStamps() {
        if (phaseStamp > RESTART_STAMPS_AT) {
            Arrays.fill(claim, 0);
            phaseStamp = 0;
        }
        if (repairStamp > RESTART_STAMPS_AT) {
            Arrays.fill(repairMark, 0);
            repairStamp = 0;
        }
    }

    void ensureLabels(int cells) {
        if (component == null) {
            component = new int[cells];
            componentSize = new int[cells];
            bfsQueue = new int[cells];
        }
    }
}
