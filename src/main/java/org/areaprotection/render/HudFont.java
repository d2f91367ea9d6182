package org.areaprotection.render;

/**
 * A 5 x 7 pixel bitmap font for the captions of run pictures: upper-case letters (lower case is drawn
 * upper case), digits and a little punctuation. Drawn straight into indexed rasters, so pictures need no
 * system font, look the same on every machine and stay byte-identical between runs. Unknown characters
 * are drawn as a box.
 */
final class HudFont {
    static final int GLYPH_W = 5;
    static final int GLYPH_H = 7;
    /** Horizontal advance per character, in font pixels (glyph plus one column of space). */
    static final int ADVANCE = GLYPH_W + 1;

    private static final long[] GLYPHS = new long[128];
    private static final long BOX;

    static {
        glyph('A', ".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#");
        glyph('B', "####.", "#...#", "#...#", "####.", "#...#", "#...#", "####.");
        glyph('C', ".###.", "#...#", "#....", "#....", "#....", "#...#", ".###.");
        glyph('D', "####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####.");
        glyph('E', "#####", "#....", "#....", "####.", "#....", "#....", "#####");
        glyph('F', "#####", "#....", "#....", "####.", "#....", "#....", "#....");
        glyph('G', ".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####");
        glyph('H', "#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#");
        glyph('I', ".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.");
        glyph('J', "..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##..");
        glyph('K', "#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#");
        glyph('L', "#....", "#....", "#....", "#....", "#....", "#....", "#####");
        glyph('M', "#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#");
        glyph('N', "#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#");
        glyph('O', ".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.");
        glyph('P', "####.", "#...#", "#...#", "####.", "#....", "#....", "#....");
        glyph('Q', ".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#");
        glyph('R', "####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#");
        glyph('S', ".####", "#....", "#....", ".###.", "....#", "....#", "####.");
        glyph('T', "#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..");
        glyph('U', "#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.");
        glyph('V', "#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#..");
        glyph('W', "#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#.");
        glyph('X', "#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#");
        glyph('Y', "#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#..");
        glyph('Z', "#####", "....#", "...#.", "..#..", ".#...", "#....", "#####");
        glyph('0', ".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###.");
        glyph('1', "..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.");
        glyph('2', ".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####");
        glyph('3', "#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###.");
        glyph('4', "...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#.");
        glyph('5', "#####", "#....", "####.", "....#", "....#", "#...#", ".###.");
        glyph('6', "..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###.");
        glyph('7', "#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#...");
        glyph('8', ".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###.");
        glyph('9', ".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##..");
        glyph('/', ".....", "....#", "...#.", "..#..", ".#...", "#....", ".....");
        glyph(':', ".....", "..#..", "..#..", ".....", "..#..", "..#..", ".....");
        glyph('=', ".....", ".....", "#####", ".....", "#####", ".....", ".....");
        glyph('-', ".....", ".....", ".....", "#####", ".....", ".....", ".....");
        glyph('.', ".....", ".....", ".....", ".....", ".....", ".##..", ".##..");
        glyph(',', ".....", ".....", ".....", ".....", ".##..", "..#..", ".#...");
        glyph('(', "...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#.");
        glyph(')', ".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#...");
        glyph(' ', ".....", ".....", ".....", ".....", ".....", ".....", ".....");
        BOX = bits("#####", "#...#", "#...#", "#...#", "#...#", "#...#", "#####");
    }

    private HudFont() {
    }

    private static void glyph(char c, String... rows) {
        GLYPHS[c] = bits(rows);
    }

    private static long bits(String... rows) {
        if (rows.length != GLYPH_H) {
            throw new AssertionError("glyph needs " + GLYPH_H + " rows");
        }
        long b = 0;
        for (int y = 0; y < GLYPH_H; y++) {
            if (rows[y].length() != GLYPH_W) {
                throw new AssertionError("glyph row '" + rows[y] + "' is not " + GLYPH_W + " wide");
            }
            for (int x = 0; x < GLYPH_W; x++) {
                if (rows[y].charAt(x) == '#') {
                    b |= 1L << (y * GLYPH_W + x);
                }
            }
        }
        return b;
    }

    private static long glyphOf(char c) {
        char u = Character.toUpperCase(c);
        if (u == ' ') {
            return 0;
        }
        long g = u < 128 ? GLYPHS[u] : 0;
        return g != 0 ? g : BOX;
    }

    /** Width in pixels of {@code text} drawn at {@code scale} (no trailing space column). */
    static int width(String text, int scale) {
        return text.isEmpty() ? 0 : (text.length() * ADVANCE - 1) * scale;
    }

    static int height(int scale) {
        return GLYPH_H * scale;
    }

    /**
     * Draws {@code text} with its top-left corner at (x0, y0) in colour {@code ink} into a raster of
     * {@code width} x {@code height} pixels; pixels outside the raster are clipped.
     */
    static void draw(byte[] pix, int width, int height, int x0, int y0, String text, int scale, byte ink) {
        for (int i = 0; i < text.length(); i++) {
            long g = glyphOf(text.charAt(i));
            int gx = x0 + i * ADVANCE * scale;
            for (int y = 0; y < GLYPH_H; y++) {
                for (int x = 0; x < GLYPH_W; x++) {
                    if ((g & (1L << (y * GLYPH_W + x))) == 0) {
                        continue;
                    }
                    for (int dy = 0; dy < scale; dy++) {
                        int py = y0 + y * scale + dy;
                        if (py < 0 || py >= height) {
                            continue;
                        }
                        for (int dx = 0; dx < scale; dx++) {
                            int px = gx + x * scale + dx;
                            if (px >= 0 && px < width) {
                                pix[py * width + px] = ink;
                            }
                        }
                    }
                }
            }
        }
    }
}
