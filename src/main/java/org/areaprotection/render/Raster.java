package org.areaprotection.render;

import java.util.Arrays;

/**
 * Drawing primitives on row-major rasters of palette indices, all {@code width} pixels wide: filled
 * rectangles, rings, discs and the shapes of the three kinds of agent. Nothing is clipped: callers pass
 * rectangles inside the raster. Holds no pixels itself, so one instance serves a picture's static layer
 * and every frame painted over a copy of it.
 */
final class Raster {
    private final int width;

    Raster(int width) {
        this.width = width;
    }

    /** A moving attacker: a red disc (a red square below {@link RunPainter#DETAIL} pixels). */
    void attacker(byte[] pix, int x, int y, int size, int inset) {
        if (size < RunPainter.DETAIL) {
            fill(pix, x, y, size, size, Ink.ATTACKER);
        } else {
            disc(pix, x + inset, y + inset, size - 2 * inset, Ink.ATTACKER);
        }
    }

    /**
     * An arrived attacker on its captured target: a dark crimson square with an amber rim, distinct
     * from both a moving attacker (red disc) and a free target (amber); a flat dark crimson cell below
     * {@link RunPainter#DETAIL} pixels.
     */
    void arrived(byte[] pix, int x, int y, int size) {
        if (size < RunPainter.DETAIL) {
            fill(pix, x, y, size, size, Ink.CAPTURED);
            return;
        }
        fill(pix, x, y, size, size, Ink.TARGET);
        int in = Math.max(1, size / 8);
        fill(pix, x + in, y + in, size - 2 * in, size - 2 * in, Ink.CAPTURED);
    }

    /** A defender: a blue square inset in its cell (a flat blue cell below {@link RunPainter#DETAIL} pixels). */
    void defender(byte[] pix, int x, int y, int size, int inset) {
        if (size < RunPainter.DETAIL) {
            fill(pix, x, y, size, size, Ink.DEFENDER);
        } else {
            fill(pix, x + inset, y + inset, size - 2 * inset, size - 2 * inset, Ink.DEFENDER);
        }
    }

    /** The {@code w} x {@code h} rectangle at (x, y). */
    void fill(byte[] pix, int x, int y, int w, int h, Ink ink) {
        byte v = ink.index();
        for (int j = 0; j < h; j++) {
            int row = (y + j) * width + x;
            Arrays.fill(pix, row, row + w, v);
        }
    }

    /** The border, {@code w} pixels thick, of the {@code size} x {@code size} square at (x, y). */
    void ring(byte[] pix, int x, int y, int size, int w, Ink ink) {
        if (size <= 2 * w) {
            fill(pix, x, y, size, size, ink);
            return;
        }
        fill(pix, x, y, size, w, ink);
        fill(pix, x, y + size - w, size, w, ink);
        fill(pix, x, y + w, w, size - 2 * w, ink);
        fill(pix, x + size - w, y + w, w, size - 2 * w, ink);
    }

    /** A filled disc of diameter {@code q} in the q x q square at (x, y). */
    void disc(byte[] pix, int x, int y, int q, Ink ink) {
        byte v = ink.index();
        long r2 = (long) q * q;
        for (int j = 0; j < q; j++) {
            long dy = 2L * j + 1 - q;
            for (int i = 0; i < q; i++) {
                long dx = 2L * i + 1 - q;
                if (dx * dx + dy * dy <= r2 + q / 2) {
                    pix[(y + j) * width + x + i] = v;
                }
            }
        }
    }
}
