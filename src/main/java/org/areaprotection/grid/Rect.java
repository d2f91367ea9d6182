package org.areaprotection.grid;

import org.areaprotection.Echo;
import org.areaprotection.InputException;

/**
 * An axis-aligned rectangle of cells with inclusive corners, x = column, y = row: the form in which
 * placements name where attackers start, where defenders start and where the targets lie.
 */
public record Rect(int x0, int y0, int x1, int y1) {
    public Rect {
        if (x1 < x0 || y1 < y0) {
            throw new IllegalArgumentException("rectangle " + x0 + "," + y0 + "," + x1 + "," + y1
                    + " has its second corner before its first");
        }
    }

    /**
     * Parses {@code x0,y0,x1,y1}.
     *
     * @param what names the source in the error message, e.g. {@code --attacker-area}
     * @throws InputException on anything but four integers in order
     */
    public static Rect parse(String text, String what) {
        String[] parts = text.split(",", -1);
        if (parts.length != 4) {
            throw new InputException(what + " " + Echo.quote(text) + ": expected x0,y0,x1,y1 (inclusive corners)");
        }
        int[] v = new int[4];
        for (int i = 0; i < 4; i++) {
            try {
                v[i] = Integer.parseInt(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new InputException(what + " " + Echo.quote(text) + ": " + Echo.quote(parts[i].trim()) + " is not an integer");
            }
        }
        if (v[2] < v[0] || v[3] < v[1]) {
            throw new InputException(what + " " + Echo.quote(text) + ": x1,y1 must not be smaller than x0,y0");
        }
        return new Rect(v[0], v[1], v[2], v[3]);
    }

    public int width() {
        return x1 - x0 + 1;
    }

    public int height() {
        return y1 - y0 + 1;
    }

    public boolean contains(int x, int y) {
        return x >= x0 && x <= x1 && y >= y0 && y <= y1;
    }

    public boolean intersects(Rect o) {
        return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
    }

    /** True when the whole rectangle lies on {@code map}. */
    public boolean fits(GridMap map) {
        return x0 >= 0 && y0 >= 0 && x1 < map.width() && y1 < map.height();
    }

    /** The passable cells inside, in increasing cell order. The rectangle must fit the map. */
    public int[] freeCells(GridMap map) {
        int n = 0;
        int[] out = new int[width() * height()];
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                int c = map.cell(x, y);
                if (map.isPassable(c)) {
                    out[n++] = c;
                }
            }
        }
        return java.util.Arrays.copyOf(out, n);
    }

    @Override
    public String toString() {
        return x0 + "," + y0 + "," + x1 + "," + y1;
    }
}
