package org.areaprotection;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Consumer;

/**
 * The outputs of one command, committed together: each file is written in full to a temporary sibling
 * as soon as it is staged, and only {@link #commit} moves them all into place. A command that fails
 * after staging some files (a bad flag found late, a picture that cannot be written) closes the set
 * without committing, and {@link #close} removes the temporary files and the folders the set created, so
 * nothing is left behind and no earlier file of the same name is touched.
 *
 * <p>Use it in a try-with-resources block: stage, stage, ..., {@code commit()}. Staging the same file
 * twice is an {@link InputException} (two outputs of one command named alike). A staged deletion ({@link #remove}) takes effect at commit, like a
 * write. The moves are same-folder renames, so once every file is written they do not fail in
 * practice; readers see the old file or the whole new one. Files get {@code rw-r--r--}, not the private
 * permissions of a temporary file. Not thread-safe.
 */
public final class OutputSet implements AutoCloseable {
    private final Map<Path, Path> staged = new LinkedHashMap<>(); // target (absolute) -> temporary, or null to delete
    private final List<Path> createdDirs = new ArrayList<>();
    private boolean committed;

    /**
     * Stages what {@code stage} writes in a new set and commits it: the try-with-resources block of a
     * command with its own outputs, for callers that write one file (or a few) on their own. When
     * {@code stage} throws, nothing it staged appears.
     */
    public static void commitAll(Consumer<OutputSet> stage) {
        Objects.requireNonNull(stage, "stage");
        try (OutputSet set = new OutputSet()) {
            stage.accept(set);
            set.commit();
        }
    }

    /**
     * Writes what {@code body} produces to a temporary file for {@code file}; see {@link #commit}.
     *
     * @return the number of bytes written
     * @throws InputException naming the file when it cannot be written (a folder in the way, no permission)
     */
    public long write(Path file, AtomicFile.Body body) {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(body, "body");
        if (committed) {
            throw new IllegalStateException("the set was committed");
        }
        Path abs = claim(file);
        Path dir = abs.getParent();
        Path tmp = null;
        try {
            if (dir != null) {
                createFolders(file, dir);
            }
            if (Files.isDirectory(abs)) {
                throw new InputException(file + ": cannot write, it is a folder");
            }
            tmp = Files.createTempFile(dir, "." + abs.getFileName(), ".tmp");
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                body.writeTo(out);
            }
            if (FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
                Files.setPosixFilePermissions(tmp, PosixFilePermissions.fromString("rw-r--r--"));
            }
        } catch (IOException | RuntimeException e) {
            deleteQuietly(tmp);
            if (e instanceof InputException ie) {
                throw ie;
            }
            if (e instanceof RuntimeException re) {
                throw re;
            }
            throw new InputException(file + ": cannot write (" + e.getMessage() + ")");
        }
        staged.put(abs, tmp);
        try {
            return Files.size(tmp);
        } catch (IOException e) {
            return 0;
        }
    }

    /** Writes UTF-8 text; see {@link #write(Path, AtomicFile.Body)}. */
    public void writeText(Path file, String text) {
        Objects.requireNonNull(text, "text");
        write(file, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    /** Removes {@code file} at commit, if it exists (a stale companion of a file written now). */
    public void remove(Path file) {
        staged.put(claim(file), null);
    }

    private Path claim(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        if (staged.containsKey(abs)) {
            throw new InputException(file + ": named for two outputs of the same command");
        }
        return abs;
    }

    /**
     * Moves every staged file into place, replacing what was there, in the order staged.
     *
     * @throws InputException naming the file when a move fails (files moved before it stay)
     */
    public void commit() {
        if (committed) {
            throw new IllegalStateException("the set was committed");
        }
        committed = true;
        for (Map.Entry<Path, Path> e : staged.entrySet()) {
            try {
                if (e.getValue() == null) {
                    Files.deleteIfExists(e.getKey());
                } else {
                    Files.move(e.getValue(), e.getKey(), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                }
            } catch (IOException ex) {
                throw new InputException(e.getKey() + ": cannot " + (e.getValue() == null ? "remove" : "write") + " (" + ex.getMessage() + ")");
            }
        }
        staged.clear();
        createdDirs.clear();
    }

    /** Without a commit: deletes the temporary files and the (then empty) folders the set created. */
    @Override
    public void close() {
        for (Path tmp : staged.values()) {
            deleteQuietly(tmp);
        }
        staged.clear();
        for (int i = createdDirs.size() - 1; i >= 0; i--) {
            deleteQuietly(createdDirs.get(i));
        }
        createdDirs.clear();
    }

    /** Creates the missing folders of {@code dir}, remembering them; a file in the way is named. */
    private void createFolders(Path file, Path dir) throws IOException {
        List<Path> missing = new ArrayList<>();
        Path p = dir;
        while (p != null && !Files.exists(p)) {
            missing.add(p);
            p = p.getParent();
        }
        if (p != null && !Files.isDirectory(p)) {
            throw new InputException(file + ": cannot write, " + p + " is not a folder");
        }
        for (int i = missing.size() - 1; i >= 0; i--) {
            Files.createDirectory(missing.get(i));
            createdDirs.add(missing.get(i));
        }
    }

    private static void deleteQuietly(Path p) {
        if (p == null) {
            return;
        }
        try {
            Files.deleteIfExists(p);
        } catch (IOException e) {
            // a leftover temporary file is harmless; the error that led here matters more
        }
    }
}
