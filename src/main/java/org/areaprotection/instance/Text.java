package org.areaprotection.instance;

import java.nio.charset.Charset;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.TextFiles;

/** Reading helpers shared by the loaders: lines without their line ends, fields with their columns. */
final class Text {
    private Text() {
    }

    /** The file's lines, CR of CRLF removed; a missing final newline is fine. */
    static List<String> lines(Path file, Charset charset) {
        return TextFiles.readLines(file, charset);
    }

    /** Splits text into lines, accepting LF and CRLF and a missing final newline. */
    static List<String> split(String text) {
        return TextFiles.lines(text);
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
