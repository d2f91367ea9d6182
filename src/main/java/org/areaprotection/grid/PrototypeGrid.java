package org.areaprotection.grid;

import java.util.List;
import org.areaprotection.InputException;

/**
 * The grid of a file in the 2017 prototype's form: the grid rows (optionally under a MovingAI header),
 * then a line {@code Agents:} and the agents, which {@code instance.PrototypeFile} reads. Only {@code .}
 * is passable; {@code G S @ O T W} are obstacles, as the prototype reads them.
 */
final class PrototypeGrid implements MapReader {
    private static final String BLOCKED = "GS@OTW";

    /** True for the prototype's form: some line is {@code Agents:}. */
    @Override
    public boolean reads(List<String> lines) {
        return agentsLine(lines) >= 0;
    }

    private static int agentsLine(List<String> lines) {
        for (int i = 0; i < lines.size(); i++) {
            String t = lines.get(i).trim();
            if (t.equals("Agents:") || t.equals("Agents")) {
                return i;
            }
        }
        return -1;
    }

    @Override
    public GridMap read(String name, String mapName, List<String> lines) {
        int agentsAt = agentsLine(lines);
        int first;
        int width;
        int height;
        if (agentsAt > 0 && lines.get(0).trim().startsWith("type")) {
            int h = -1;
            int w = -1;
            int i = 1;
            while (true) {
                if (i >= agentsAt) {
                    throw InputException.at(name, i + 1, 0, "expected the header line 'map' before the grid");
                }
                String t = lines.get(i).trim();
                if (t.equals("map")) {
                    break;
                } else if (t.startsWith("height")) {
                    h = size(name, i + 1, t, "height");
                } else if (t.startsWith("width")) {
                    w = size(name, i + 1, t, "width");
                } else {
                    throw InputException.at(name, i + 1, 1, "expected header line 'height H', 'width W' or 'map', found '"
                            + abbreviate(t) + "'");
                }
                i++;
            }
            if (h < 0 || w < 0) {
                throw InputException.at(name, i + 1, 0, "header without " + (h < 0 ? "'height H'" : "'width W'") + " before 'map'");
            }
            first = i + 1;
            width = w;
            height = h;
            if (first + height > agentsAt) {
                throw InputException.at(name, agentsAt + 1, 0, "too few rows before 'Agents:': header says height " + height
                        + ", found " + (agentsAt - first));
            }
            for (int j = first + height; j < agentsAt; j++) {
                if (!lines.get(j).isBlank()) {
                    throw InputException.at(name, j + 1, 0, "too many rows: header says height " + height);
                }
            }
        } else {
            first = 0;
            int end = agentsAt;
            while (end > 0 && lines.get(end - 1).isBlank()) {
                end--;
            }
            if (end == 0) {
                throw InputException.at(name, agentsAt + 1, 0, "no grid rows before 'Agents:'");
            }
            width = lines.get(0).length();
            height = end;
            if (width == 0) {
                throw InputException.at(name, 1, 0, "empty grid row (the grid comes first, then 'Agents:')");
            }
        }
        if ((long) width * height > Integer.MAX_VALUE / 4) {
            throw InputException.at(name, first, 0, "map too large: " + width + " x " + height);
        }
        boolean[] passable = new boolean[width * height];
        char[] terrain = new char[width * height];
        for (int y = 0; y < height; y++) {
            String row = lines.get(first + y);
            int lineNo = first + y + 1;
            if (row.length() != width) {
                throw InputException.at(name, lineNo, Math.min(row.length(), width) + 1, "row has " + row.length()
                        + " characters, expected " + width);
            }
            for (int x = 0; x < width; x++) {
                char c = row.charAt(x);
                terrain[y * width + x] = c;
                if (c == '.') {
                    passable[y * width + x] = true;
                } else if (BLOCKED.indexOf(c) < 0) {
                    throw InputException.at(name, lineNo, x + 1, "unknown map character '" + printable(c)
                            + "' (the prototype reads '.' as passable; G S @ O T W as obstacles)");
                }
            }
        }
        return new GridMap(mapName, width, height, passable, terrain);
    }

    private static int size(String name, int lineNo, String t, String key) {
        String v = t.substring(key.length()).trim();
        int n;
        try {
            n = Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw InputException.at(name, lineNo, key.length() + 2, key + " '" + abbreviate(v) + "' is not a number");
        }
        if (n <= 0) {
            throw InputException.at(name, lineNo, key.length() + 2, key + " must be positive, got " + n);
        }
        return n;
    }

    private static String abbreviate(String s) {
        return s.length() > 40 ? s.substring(0, 40) + "..." : s;
    }

    private static String printable(char c) {
        return c < 32 || c > 126 ? String.format("\\u%04x", (int) c) : String.valueOf(c);
    }
}
