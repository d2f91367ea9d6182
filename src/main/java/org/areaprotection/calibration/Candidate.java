package org.areaprotection.calibration;

import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * One map a calibration may choose.
 *
 * @param label       its name in the runs' {@code map} column: letters, digits, {@code . _ + -} only
 * @param map         the map
 * @param description how to make it again (a window's source, offset and transform; a file's path)
 */
public record Candidate(String label, GridMap map, String description) {
    public Candidate {
        Objects.requireNonNull(label, "label");
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(description, "description");
        if (!label.matches("[A-Za-z0-9._+-]+")) {
            throw new IllegalArgumentException("candidate label '" + label + "' has characters other than letters, digits, . _ + -");
        }
    }
}
