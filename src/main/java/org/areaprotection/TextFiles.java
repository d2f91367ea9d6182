package org.areaprotection;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reading a user's text file, the one way every loader does it: the whole file, decoded strictly (bad
 * bytes are reported, never silently replaced), every failure an {@link InputException} whose one line
 * names the file.
 */
public final class TextFiles {
    private TextFiles() {
    }

    /**
     * The file's text.
     *
     * @throws InputException when the file is missing, unreadable, or not text in {@code charset}
     */
    public static String read(Path file, Charset charset) {
        try {
            return charset.newDecoder().decode(ByteBuffer.wrap(Files.readAllBytes(file))).toString();
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (CharacterCodingException e) {
            throw new InputException(file + ": not " + charset.name() + " text");
        } catch (IOException | RuntimeException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
    }

    /** The file's lines, as {@link #lines(String)} splits them. */
    public static List<String> readLines(Path file, Charset charset) {
        return lines(read(file, charset));
    }

    /** Splits text into lines, accepting LF and CRLF and a missing final newline (no empty last line). */
    public static List<String> lines(String text) {
        List<String> out = new ArrayList<>();
        int start = 0;
        int n = text.length();
        while (start < n) {
            int nl = text.indexOf('\n', start);
            int end = nl < 0 ? n : nl;
            int e = end > start && text.charAt(end - 1) == '\r' ? end - 1 : end;
            out.add(text.substring(start, e));
            start = end + 1;
        }
        return out;
    }
}
