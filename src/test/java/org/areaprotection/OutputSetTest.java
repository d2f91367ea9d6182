package org.areaprotection;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OutputSetTest {
    private static List<String> files(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(p -> !p.equals(dir)).map(p -> dir.relativize(p).toString()).sorted().toList();
        }
    }

    @Test
    void nothingAppearsWithoutACommitAndCreatedFoldersGoAgain(@TempDir Path dir) throws IOException {
        Path old = Files.writeString(dir.resolve("a.txt"), "old");
        try (OutputSet set = new OutputSet()) {
            set.writeText(dir.resolve("a.txt"), "new");
            set.writeText(dir.resolve("deep/er/b.txt"), "b");
            assertEquals("old", Files.readString(old), "not before the commit");
        }
        assertEquals(List.of("a.txt"), files(dir));
        assertEquals("old", Files.readString(old));
    }

    @Test
    void aCommitPutsEveryFileInPlaceAndRemovesWhatWasStagedForRemoval(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("a.txt"), "old");
        Files.writeString(dir.resolve("stale.groups"), "x");
        try (OutputSet set = new OutputSet()) {
            assertEquals(3, set.write(dir.resolve("a.txt"), out -> out.write("new".getBytes())));
            set.writeText(dir.resolve("sub/b.txt"), "b");
            set.remove(dir.resolve("stale.groups"));
            assertTrue(Files.exists(dir.resolve("stale.groups")));
            set.commit();
        }
        assertEquals(List.of("a.txt", "sub", "sub/b.txt"), files(dir));
        assertEquals("new", Files.readString(dir.resolve("a.txt")));
    }

    @Test
    void aFileInTheWayOrTwoOutputsOfOneNameAreOneLineEach(@TempDir Path dir) throws IOException {
        Path file = Files.writeString(dir.resolve("f"), "x");
        try (OutputSet set = new OutputSet()) {
            InputException e = assertThrows(InputException.class, () -> set.writeText(file.resolve("g/h.txt"), "y"));
            assertEquals(file.resolve("g/h.txt") + ": cannot write, " + file + " is not a folder", e.getMessage());
            set.writeText(dir.resolve("o.txt"), "1");
            e = assertThrows(InputException.class, () -> set.writeText(dir.resolve("./o.txt"), "2"));
            assertTrue(e.getMessage().endsWith("named for two outputs of the same command"), e.getMessage());
            assertThrows(InputException.class, () -> set.writeText(dir, "a folder"));
        }
        assertEquals(List.of("f"), files(dir));
    }

    @Test
    void aBodyThatFailsLeavesNoTemporaryFile(@TempDir Path dir) throws IOException {
        try (OutputSet set = new OutputSet()) {
            assertThrows(IllegalStateException.class, () -> set.write(dir.resolve("x"), out -> {
                out.write(1);
                throw new IllegalStateException("boom");
            }));
        }
        assertFalse(Files.list(dir).findAny().isPresent());
    }

    @Test
    void echoQuotesEscapesAndCuts() {
        assertEquals("'a\\nb\\r\\t\\x00\\x1b[1m\\u00ad'", Echo.quote("a\nb\r\t\u0000\u001b[1m\u00ad"));
        assertEquals("'caf\u00e9 \\\\x'", Echo.quote("caf\u00e9 \\\\x"));
        assertEquals("'" + "x".repeat(80) + "...'", Echo.quote("x".repeat(200)));
        assertEquals("(none)", Echo.quote(null));
        assertEquals("one \\ufffd two", Echo.oneLine("one \ufffd two"));
    }
}
