package org.areaprotection.render;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Objects;
import org.areaprotection.InputException;

/**
 * Writes a binary file through a temporary sibling and a rename, so that a failure never leaves half a
 * picture under the requested name (the byte counterpart of {@code PlanFile.writeAtomically}).
 */
final class AtomicFile {
    /** Produces the file's bytes. */
    interface Body {
        void writeTo(OutputStream out) throws IOException;
    }

    private AtomicFile() {
    }

    /** @throws InputException naming the file when it cannot be written */
    static void write(Path file, Body body) {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(body, "body");
        Path abs = file.toAbsolutePath();
        Path dir = abs.getParent();
        try {
            if (dir != null) {
                Files.createDirectories(dir);
            }
            Path tmp = Files.createTempFile(dir, abs.getFileName().toString(), ".tmp");
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                body.writeTo(out);
            } catch (IOException | RuntimeException e) {
                Files.deleteIfExists(tmp);
                throw e;
            }
            Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            throw new InputException(file + ": cannot write (" + e.getMessage() + ")");
        }
    }
}
