package org.areaprotection.instance;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;

/** Reading helpers shared by the loaders: lines without their line ends, fields with their columns. */
final class Text {
    private Text() {
    }

    /** The file's lines, CR of CRLF removed; a missing final newline is fine. */
    static List<String> lines(Path file, Charset charset) {
        String text;
        try {
            // a strict decoder: bad bytes are reported, never silently replaced
            text = charset.newDecoder().decode(ByteBuffer.wrap(Files.readAllBytes(file))).toString();
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (CharacterCodingException e) {
            throw new InputException(file + ": not " + charset.name() + " text");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
        return split(text);
    }

    /** Splits text into lines, accepting LF and CRLF and a missing final newline. */
    static List<String> split(String text) {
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

    /** A field of a line and the 1-based column where it begins. */
    record Field(String text, int column) {
    }

    /** Splits on the separator character, keeping empty fields. */
    static List<Field> splitOn(String line, char sep) {
        List<Field> out = new ArrayList<>();
        int start = 0;
        while (true) {
            int i = line.indexOf(sep, start);
            int end = i < 0 ? line.length() : i;
            out.add(new Field(line.substring(start, end), start + 1));
            if (i < 0) {
                return out;
            }
            start = i + 1;
        }
    }

    /** Splits on runs of spaces and tabs; no empty fields. */
    static List<Field> splitWhitespace(String line) {
        List<Field> out = new ArrayList<>();
        int i = 0;
        int n = line.length();
        while (i < n) {
            while (i < n && (line.charAt(i) == ' ' || line.charAt(i) == '\t')) {
                i++;
            }
            int start = i;
            while (i < n && line.charAt(i) != ' ' && line.charAt(i) != '\t') {
                i++;
            }
            if (i > start) {
                out.add(new Field(line.substring(start, i), start + 1));
            }
        }
        return out;
    }

    /** Parses an int field; {@code what} names it in the message. */
    static int parseInt(String file, int line, Field f, String what) {
        String t = f.text().trim();
        try {
            return Integer.parseInt(t);
        } catch (NumberFormatException e) {
            int col = f.column() + leading(f.text());
            throw InputException.at(file, line, col, what + " '" + abbreviate(t) + "' is not an integer");
        }
    }

    static int leading(String s) {
        int i = 0;
        while (i < s.length() && (s.charAt(i) == ' ' || s.charAt(i) == '\t')) {
            i++;
        }
        return i;
    }

    static boolean isBlank(String s) {
        return s.isBlank();
    }

    static String abbreviate(String s) {
        return s.length() > 40 ? s.substring(0, 40) + "..." : s;
    }
}
