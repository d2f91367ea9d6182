package org.areaprotection.testing;

import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The one way tests find files: inside the repository, never beside it. Surefire runs the tests from the
 * repository root (pom.xml); the root is found from the working directory upwards as the folder holding
 * {@code pom.xml} and {@code maps/}. A file that is not there fails the test instead of skipping it.
 */
public final class RepoFiles {
    private RepoFiles() {
    }

    /** The repository root. */
    public static Path root() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isRegularFile(p.resolve("pom.xml")) && Files.isDirectory(p.resolve("maps"))) {
                return p;
            }
        }
        throw new AssertionError("no repository (pom.xml and maps/) at or above " + Path.of("").toAbsolutePath());
    }

    /** A file of the repository, by its path from the root; it must exist. */
    public static Path file(String relative) {
        Path f = root().resolve(relative);
        if (!Files.exists(f)) {
            throw new AssertionError("missing in the repository: " + relative);
        }
        return f;
    }

    /** A MovingAI file committed under {@code maps/movingai/} (see its PROVENANCE.md). */
    public static Path movingAi(String name) {
        return file("maps/movingai/" + name);
    }
}
