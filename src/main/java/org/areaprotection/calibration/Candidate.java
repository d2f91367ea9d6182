package org.areaprotection.calibration;

import java.util.Map;
import java.util.Objects;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Placement;

/**
 * One map a calibration may choose, with the rectangles it brings, if any.
 *
 * @param label       its name in the runs' {@code map} column: letters, digits, {@code . _ + -} only
 * @param map         the map
 * @param description how to make it again (a window's source, offset and transform; a file's path; a house's parameters)
 * @param areas       rectangles that replace the scenario's for the placements named (e.g. the house family's
 *                    {@code separated} defenders in another room); empty: the scenario's rectangles everywhere
 */
public record Candidate(String label, GridMap map, String description, Map<String, Placement> areas) {
    public Candidate {
        Objects.requireNonNull(label, "label");
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(description, "description");
        areas = Map.copyOf(areas);
        if (!label.matches("[A-Za-z0-9._+-]+")) {
            throw new IllegalArgumentException("candidate label '" + label + "' has characters other than letters, digits, . _ + -");
        }
    }

    /** A candidate that plays on the scenario's rectangles. */
    public Candidate(String label, GridMap map, String description) {
        this(label, map, description, Map.of());
    }
}
