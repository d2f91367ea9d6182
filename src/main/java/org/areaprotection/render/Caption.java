package org.areaprotection.render;

import java.util.ArrayList;
import java.util.List;

/**
 * The caption above a run picture: the step counter and the running score (on one line, or on two when
 * one does not fit the map's width), then a legend of swatches that wraps at the picture width. Its
 * layout depends only on the scene and the map's width in pixels, and fixes the picture's width (at
 * least the map's, wider when the status line needs it) and the caption's height.
 */
final class Caption {
    private enum Swatch {
        ATTACKER, ARRIVED, DEFENDER, TARGET, GOAL, BOTTLENECK
    }

    private final RunScene scene;
    private final int textScale;
    private final int pad;
    private final boolean twoLines;
    private final int lineH;
    private final int width;
    private final int height;
    private final List<int[]> legend;

    /** Lays out the caption of {@code scene} over a map {@code mapW} pixels wide. */
    Caption(RunScene scene, int mapW) {
        this.scene = scene;
        int steps = scene.steps();
        int m = scene.attackers();
        String widest = status(steps, steps, m, m);
        int scale = mapW >= 360 ? 2 : 1;
        boolean two = false;
        if (HudFont.width(widest, scale) + 4 * scale > mapW && scale > 1) {
            scale = 1;
        }
        if (HudFont.width(widest, scale) + 4 * scale > mapW) {
            two = true;
        }
        textScale = scale;
        pad = 2 * scale;
        twoLines = two;
        int statusW = two ? Math.max(HudFont.width(stepText(steps, steps), scale), HudFont.width(scoreText(m, m), scale))
                : HudFont.width(widest, scale);
        width = Math.max(mapW, statusW + 2 * pad);
        lineH = HudFont.height(scale) + pad;
        legend = layoutLegend(width);
        int legendRows = 0;
        for (int[] item : legend) {
            legendRows = Math.max(legendRows, item[2] + 1);
        }
        height = pad + (two ? 2 : 1) * lineH + legendRows * lineH;
    }

    /** The picture's width in pixels. */
    int width() {
        return width;
    }

    /** The caption's height in pixels. */
    int height() {
        return height;
    }

    private static String stepText(int step, int steps) {
        return "STEP " + step + "/" + steps;
    }

    private static String scoreText(int arrived, int m) {
        return "ARRIVED " + arrived + "/" + m;
    }

    private static String status(int step, int steps, int arrived, int m) {
        return stepText(step, steps) + "  " + scoreText(arrived, m);
    }

    /** Writes the status line(s) after {@code step}, with {@code arrived} attackers on their targets. */
    void drawStatus(byte[] pix, int step, int arrived) {
        int steps = scene.steps();
        int m = scene.attackers();
        byte ink = Ink.TEXT.index();
        if (twoLines) {
            HudFont.draw(pix, width, height, pad, pad, stepText(step, steps), textScale, ink);
            HudFont.draw(pix, width, height, pad, pad + lineH, scoreText(arrived, m), textScale, ink);
        } else {
            HudFont.draw(pix, width, height, pad, pad, status(step, steps, arrived, m), textScale, ink);
        }
    }

    /** Legend items as {swatch ordinal, x, row}; rows wrap at the picture width; empty if one item does not fit. */
    private List<int[]> layoutLegend(int w) {
        List<int[]> items = new ArrayList<>();
        int sw = HudFont.height(textScale);
        int x = pad;
        int row = 0;
        for (Swatch s : Swatch.values()) {
            if (s == Swatch.BOTTLENECK && scene.groupCount() == 0) {
                continue;
            }
            int itemW = sw + textScale * 2 + HudFont.width(s.name(), textScale);
            if (pad + itemW + pad > w) {
                return List.of();
            }
            if (x + itemW + pad > w) {
                row++;
                x = pad;
            }
            items.add(new int[] {s.ordinal(), x, row});
            x += itemW + 3 * HudFont.ADVANCE * textScale / 2;
        }
        return items;
    }

    /** Draws the legend, the same on every frame, into the static layer {@code base}. */
    void drawLegend(byte[] base, Raster raster) {
        int sw = HudFont.height(textScale);
        int top = pad + (twoLines ? 2 : 1) * lineH;
        for (int[] item : legend) {
            Swatch s = Swatch.values()[item[0]];
            int x = item[1];
            int y = top + item[2] * lineH;
            raster.fill(base, x, y, sw, sw, Ink.FREE);
            switch (s) {
                case ATTACKER -> raster.attacker(base, x, y, sw, Math.max(1, sw / 7));
                case ARRIVED -> {
                    raster.fill(base, x, y, sw, sw, Ink.TARGET);
                    raster.arrived(base, x, y, sw);
                }
                case DEFENDER -> raster.defender(base, x, y, sw, Math.max(1, sw / 7));
                case TARGET -> raster.fill(base, x, y, sw, sw, Ink.TARGET);
                case GOAL -> raster.ring(base, x, y, sw, Math.max(1, textScale), Ink.GOAL);
                case BOTTLENECK -> {
                    raster.fill(base, x, y, sw, sw, Ink.GROUP);
                    raster.ring(base, x, y, sw, Math.max(1, textScale), Ink.GROUP_EDGE);
                }
                default -> throw new AssertionError(s);
            }
            HudFont.draw(base, width, height, x + sw + textScale * 2, y, s.name(), textScale, Ink.TEXT.index());
        }
    }
}
