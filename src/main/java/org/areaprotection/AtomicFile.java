package org.areaprotection;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Objects;

/**
 * Writes one file through a temporary sibling and a rename, so that a crash or an error never leaves
 * half a result under the requested name: readers see the old file or the whole new one. The file gets
 * the ordinary {@code rw-r--r--} permissions, not the private ones of a temporary file. A one-file
 * {@link OutputSet}; commands with several outputs use a set so that they appear together or not at all.
 */
public final class AtomicFile {
    /** Produces the file's bytes. */
    @FunctionalInterface
    public interface Body {
        void writeTo(OutputStream out) throws IOException;
    }

    private AtomicFile() {
    }

    /** Writes UTF-8 text. @throws InputException naming the file when it cannot be written */
    public static void writeText(Path file, String text) {
        Objects.requireNonNull(text, "text");
        write(file, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    /** Writes what {@code body} produces. @throws InputException naming the file when it cannot be written */
    public static void write(Path file, Body body) {
        OutputSet.commitAll(out -> out.write(file, body));
    }
}
