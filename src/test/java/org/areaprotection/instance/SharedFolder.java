package org.areaprotection.instance;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;

/** Finds the project's shared folder (SPEC, paper, MovingAI maps) by walking up from the working directory. */
final class SharedFolder {
    private SharedFolder() {
    }

    static Optional<Path> find() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            Path s = p.resolve("shared");
            if (Files.isRegularFile(s.resolve("SPEC.md"))) {
                return Optional.of(s);
            }
        }
        return Optional.empty();
    }

    /** {@code shared/maps/movingai}, if present. */
    static Optional<Path> movingAi() {
        return find().map(s -> s.resolve("maps").resolve("movingai")).filter(Files::isDirectory);
    }
}
