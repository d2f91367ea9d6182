package org.areaprotection;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;

/** Finds the team's shared folder (SPEC, paper, MovingAI maps) beside the checkout, for tests that need it. */
public final class SharedFiles {
    private SharedFiles() {
    }

    /** The {@code shared} folder, looked up from the working directory upwards. */
    public static Optional<Path> root() {
        Path dir = Path.of("").toAbsolutePath();
        while (dir != null) {
            Path candidate = dir.resolve("shared");
            if (Files.isRegularFile(candidate.resolve("SPEC.md"))) {
                return Optional.of(candidate);
            }
            dir = dir.getParent();
        }
        return Optional.empty();
    }

    /** A file under {@code shared/maps/movingai}, if the shared folder is present. */
    public static Optional<Path> movingAi(String name) {
        return root().map(r -> r.resolve("maps").resolve("movingai").resolve(name)).filter(Files::isRegularFile);
    }
}
