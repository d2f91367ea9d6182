package org.areaprotection.scenario;

import java.util.Objects;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;

/**
 * One cell of a scenario's matrix: a map, a placement (and, for a sweep, one distance), a ratio, with
 * the counts and rectangles they imply. Seeds and strategies are not part of a cell: every
 * (cell, seed) pair is one instance, played once per strategy.
 *
 * @param mapName   the map's name in the scenario, e.g. {@code orthogonal-rooms}
 * @param map       the loaded map
 * @param placement the placement's name, e.g. {@code overlap}; for a sweep the name without distance
 * @param distance  for a sweep, how far the rectangles were moved (in units of the sweep's vectors);
 *                  -1 for an ordinary placement
 * @param ratio     the team ratio |D|:|A|
 * @param attackers number of attackers
 * @param defenders number of defenders ({@code ratio.defendersFor(attackers)})
 * @param steps     number of steps T
 * @param areas     the three rectangles, already moved for a sweep
 * @param origin    {@code file:line} of the scenario line that defined the rectangles, for messages
 */
public record Cell(String mapName, GridMap map, String placement, int distance, Ratio ratio, int attackers,
        int defenders, int steps, Placement areas, String origin) {
    public Cell {
        Objects.requireNonNull(mapName, "mapName");
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(placement, "placement");
        Objects.requireNonNull(ratio, "ratio");
        Objects.requireNonNull(areas, "areas");
        Objects.requireNonNull(origin, "origin");
    }

    /**
     * The placement as named in result tables and on the command line: {@code overlap}, or for a sweep
     * {@code side-by-side@20}.
     */
    public String placementLabel() {
        return distance < 0 ? placement : placement + "@" + distance;
    }

    /** Whether the cell belongs to a sweep. */
    public boolean isSweep() {
        return distance >= 0;
    }

    /**
     * Draws the instance of this cell for {@code seed}: {@link InstanceGenerator#generate} on the cell's
     * map, rectangles and counts, so it is a pure function of (cell, seed) and equals what {@code run}
     * draws from the same rectangles and seed given as flags.
     *
     * @throws InputException naming the scenario line when a rectangle cannot hold its agents (the
     *                        parser rules that out for every seed, so this does not happen for cells
     *                        of a parsed scenario)
     */
    public Instance instance(long seed) {
        try {
            return InstanceGenerator.generate(map, areas, attackers, defenders, steps, seed);
        } catch (InputException e) {
            throw new InputException(origin + ": " + mapName + " " + placementLabel() + " " + ratio + ": " + e.getMessage());
        }
    }

    @Override
    public String toString() {
        return mapName + " " + placementLabel() + " " + ratio + " (" + attackers + " attackers, " + defenders
                + " defenders, " + steps + " steps)";
    }
}
