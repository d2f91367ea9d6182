package org.areaprotection;

import java.nio.file.Path;

/**
 * The rule for a file name recorded inside an output file ({@code map_file=} of plan and instance files):
 * it must be one non-empty line, or the line splits and the file cannot be read back. Checked before
 * anything is run or written, so a map whose file name holds a line break fails at once.
 */
public final class RecordedName {
    private RecordedName() {
    }

    /**
     * Returns {@code name} when it can be recorded in {@code into}.
     *
     * @throws InputException naming {@code into} and the name (quoted) otherwise
     */
    public static String require(String name, Path into) {
        if (name == null || name.isEmpty()) {
            throw new InputException(into + ": cannot record the map's file name in it (no file name)");
        }
        if (name.indexOf('\n') >= 0 || name.indexOf('\r') >= 0) {
            throw new InputException(into + ": cannot record the map's file name " + Echo.quote(name)
                    + " in it (a line break in the name); rename the map file");
        }
        return name;
    }
}
