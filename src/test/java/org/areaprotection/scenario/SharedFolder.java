package org.areaprotection.scenario;

import java.nio.file.Files;
import java.nio.file.Path;

/** Finds the project's shared/ folder (SPEC, paper, MovingAI maps) by walking up from the working directory. */
final class SharedFolder {
    private SharedFolder() {
    }

    /** The folder holding SPEC.md, or null when there is none above the working directory. */
    static Path find() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isRegularFile(p.resolve("shared/SPEC.md"))) {
                return p.resolve("shared");
            }
        }
        return null;
    }
}
