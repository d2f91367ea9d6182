package org.areaprotection.grid;

import org.areaprotection.InputException;

/**
 * The MovingAI {@code .map} format: {@code type octile}, {@code height H}, {@code width W}, {@code map},
 * then H rows of W characters. Passable: {@code . G S}; blocked: {@code @ O T W}. LF and CRLF line ends
 * and a missing final newline are accepted; anything else is an {@link InputException} naming file,
 * line and column.
 */
final class MapFormat implements MapReader {
    /** Any lines: the format of last resort, whose errors explain what a map file must look like. */
    @Override
    public boolean reads(java.util.List<String> lines) {
        return true;
    }

    @Override
    public GridMap read(String file, String name, java.util.List<String> lines) {
        return parse(file, name, lines.toArray(new String[0]));
    }

    static boolean passableChar(char c, String file, int line, int column) {
        switch (c) {
            case '.', 'G', 'S':
                return true;
            case '@', 'O', 'T', 'W':
                return false;
            default:
                throw InputException.at(file, line, column, "unknown map character '" + printable(c)
                        + "' (passable: . G S; blocked: @ O T W)");
        }
    }

    private static String printable(char c) {
        return c < 32 || c > 126 ? String.format("\\u%04x", (int) c) : String.valueOf(c);
    }

    /** Parses the lines of a MovingAI file (line ends removed). */
    static GridMap parse(String file, String name, String[] lines) {
        int count = lines.length;
        if (count == 0) {
            throw InputException.at(file, 0, 0, "empty map file");
        }
        header(lines, count, 0, "type", file);
        int height = sizeHeader(lines, count, 1, "height", file);
        int width = sizeHeader(lines, count, 2, "width", file);
        header(lines, count, 3, "map", file);
        if ((long) width * height > Integer.MAX_VALUE / 4) {
            throw InputException.at(file, 2, 0, "map too large: " + width + " x " + height);
        }
        boolean[] passable = new boolean[width * height];
        char[] terrain = new char[width * height];
        int rows = count - 4;
        // Trailing blank lines after the grid are tolerated; anything else past H rows is an error.
        while (rows > height && lines[4 + rows - 1].isEmpty()) {
            rows--;
        }
        if (rows < height) {
            throw InputException.at(file, 4 + rows + 1, 0, "too few rows: header says height " + height + ", found " + rows);
        }
        if (rows > height) {
            throw InputException.at(file, 4 + height + 1, 0, "too many rows: header says height " + height);
        }
        for (int y = 0; y < height; y++) {
            String row = lines[4 + y];
            int lineNo = 5 + y;
            if (row.length() != width) {
                throw InputException.at(file, lineNo, Math.min(row.length(), width) + 1,
                        "row has " + row.length() + " characters, header says width " + width);
            }
            for (int x = 0; x < width; x++) {
                passable[y * width + x] = passableChar(row.charAt(x), file, lineNo, x + 1);
            }
            row.getChars(0, width, terrain, y * width);
        }
        return new GridMap(name, width, height, passable, terrain);
    }

    private static void header(String[] lines, int count, int index, String key, String file) {
        if (index >= count) {
            throw InputException.at(file, index + 1, 0, "missing header line '" + key + (key.equals("map") ? "'" : " ...'"));
        }
        String line = lines[index].trim();
        if (!line.equals(key) && !line.startsWith(key + " ")) {
            throw InputException.at(file, index + 1, 1, "expected header line '" + key
                    + (key.equals("map") ? "" : " ...") + "', found '" + line + "'");
        }
    }

    private static int sizeHeader(String[] lines, int count, int index, String key, String file) {
        header(lines, count, index, key, file);
        String value = lines[index].trim().substring(key.length()).trim();
        int v;
        try {
            v = Integer.parseInt(value);
        } catch (NumberFormatException e) {
            throw InputException.at(file, index + 1, key.length() + 2, key + " '" + value + "' is not a number");
        }
        if (v <= 0) {
            throw InputException.at(file, index + 1, key.length() + 2, key + " must be positive, got " + v);
        }
        return v;
    }

    static GridMap fromRows(String name, String... rows) {
        if (rows.length == 0) {
            throw new IllegalArgumentException("no rows");
        }
        int width = rows[0].length();
        boolean[] passable = new boolean[width * rows.length];
        char[] terrain = new char[width * rows.length];
        for (int y = 0; y < rows.length; y++) {
            if (rows[y].length() != width) {
                throw new IllegalArgumentException("row " + y + " has " + rows[y].length() + " characters, expected " + width);
            }
            for (int x = 0; x < width; x++) {
                passable[y * width + x] = passableChar(rows[y].charAt(x), name, y + 1, x + 1);
            }
            rows[y].getChars(0, width, terrain, y * width);
        }
        return new GridMap(name, width, rows.length, passable, terrain);
    }
}
