package org.areaprotection.render;

import java.awt.image.IndexColorModel;

/**
 * The 16 entries of the palette of every run picture; the ordinal is the pixel value. {@link #palette()}
 * is the palette itself, the same on every machine, so pictures are a pure function of what they show.
 */
public enum Ink {
    FREE(0xFFFFFF), WALL(0x3A3A3A), GRID(0xE6E6E6), TARGET(0xFFB000), CAPTURED(0x6E0018),
    ATTACKER(0xE3261C), DEFENDER(0x1F5BD6), GOAL(0x55A3FF), GOAL_TINT(0xBCD6FF), GROUP(0xC6EBBE),
    GROUP_EDGE(0x17862B), TEXT(0x111111), PANEL(0xF2F2F2), SPARE1(0x808080), SPARE2(0xC0C0C0),
    /** Never drawn: animation frames use it for "unchanged since the previous frame". */
    TRANSPARENT(0xFF00FF);

    private static final IndexColorModel PALETTE = buildPalette();

    private final int rgb;

    Ink(int rgb) {
        this.rgb = rgb;
    }

    /** The colour as 0xRRGGBB. */
    public int rgb() {
        return rgb;
    }

    byte index() {
        return (byte) ordinal();
    }

    /** The 16-colour palette of every picture, without transparency. */
    public static IndexColorModel palette() {
        return PALETTE;
    }

    private static IndexColorModel buildPalette() {
        Ink[] inks = values();
        byte[] r = new byte[inks.length];
        byte[] g = new byte[inks.length];
        byte[] b = new byte[inks.length];
        for (Ink ink : inks) {
            r[ink.ordinal()] = (byte) (ink.rgb >> 16);
            g[ink.ordinal()] = (byte) (ink.rgb >> 8);
            b[ink.ordinal()] = (byte) ink.rgb;
        }
        return new IndexColorModel(4, inks.length, r, g, b);
    }
}
