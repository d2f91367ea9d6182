package org.areaprotection.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import javax.imageio.ImageIO;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Placement;

/**
 * A still picture of a map with the rectangles of a placement drawn on it, written as PNG with Java2D
 * and ImageIO. Used by {@code render} and for the pictures in {@code maps/}.
 *
 * <p>Every cell is a square of {@link #scale()} pixels; cell (x, y) covers pixels
 * {@code [left + x*scale, left + (x+1)*scale)} across and likewise down from {@link #top()}, so tests can
 * read the colour of a cell back. Cells take their colour from the map's characters when
 * {@link #terrain} was given (trees green, water blue, swamp tan, walls dark), else from passability.
 * Attackers' areas are red, defenders' blue, targets' orange, each a translucent fill with an outline and
 * a letter tag; when the two teams share a rectangle (overlap) the defenders' outline is drawn just
 * inside the attackers'. Faint areas (the other positions of a sweep) are thin outlines. A title above
 * and a legend below are optional text; if the JVM cannot render text, the picture is drawn without it.
 *
 * <p>The picture is a pure function of what was set: no clock, no randomness.
 */
public final class MapPicture {
    /** Which team's rectangle an area is. */
    public enum Role {
        ATTACKERS("A", "attackers", new Color(0xD62728)),
        DEFENDERS("D", "defenders", new Color(0x1F5FD6)),
        TARGETS("T", "targets", new Color(0xFF8C00));

        private final String tag;
        private final String word;
        private final Color color;

        Role(String tag, String word, Color color) {
            this.tag = tag;
            this.word = word;
            this.color = color;
        }

        /** The outline colour. */
        public Color color() {
            return color;
        }
    }

    private record Area(Role role, Rect rect, boolean faint) {
    }

    static final Color FREE = new Color(0xECEAE2);
    static final Color SWAMP = new Color(0xD4CDA6);
    static final Color WALL = new Color(0x35353B);
    static final Color TREES = new Color(0x3B7A3F);
    static final Color WATER = new Color(0x5382CF);
    private static final Color GRID = new Color(0, 0, 0, 28);
    private static final Color INK = new Color(0x222222);
    private static final Color PAPER = Color.WHITE;
    private static final int MARGIN = 8;

    private final GridMap map;
    private char[] terrain;
    private int scale;
    private String title;
    private boolean legend = true;
    private final List<Area> areas = new ArrayList<>();
    private final List<Rect> frames = new ArrayList<>();

    private MapPicture(GridMap map) {
        this.map = map;
    }

    /** A picture of {@code map}; add areas, then {@link #image()} or {@link #writePng}. */
    public static MapPicture of(GridMap map) {
        return new MapPicture(Objects.requireNonNull(map, "map"));
    }

    /**
     * The map's characters, one per cell in cell order (as {@link GridMap#terrain()} returns them), to colour
     * trees, water and swamp apart. Without it, passable cells are light and blocked ones dark.
     *
     * @throws IllegalArgumentException when the length is not the map's number of cells
     */
    public MapPicture terrain(char[] cells) {
        Objects.requireNonNull(cells, "cells");
        if (cells.length != map.cells()) {
            throw new IllegalArgumentException("terrain has " + cells.length + " cells, the map " + map.cells());
        }
        this.terrain = cells.clone();
        return this;
    }

    /** Pixels per cell, 1 to 64; 0 (the default) picks one so that the longer side is about 720 pixels. */
    public MapPicture scale(int pixelsPerCell) {
        if (pixelsPerCell < 0 || pixelsPerCell > 64) {
            throw new IllegalArgumentException("scale must be 0 (automatic) or 1..64, got " + pixelsPerCell);
        }
        this.scale = pixelsPerCell;
        return this;
    }

    /** A line of text above the map; null for none. */
    public MapPicture title(String text) {
        this.title = text;
        return this;
    }

    /** Whether to write the legend under the map (default true). */
    public MapPicture legend(boolean on) {
        this.legend = on;
        return this;
    }

    /** Adds a rectangle; it must lie on the map. */
    public MapPicture area(Role role, Rect rect) {
        return add(role, rect, false);
    }

    /** Adds a rectangle drawn as a thin outline only, e.g. another position of a sweep. */
    public MapPicture faintArea(Role role, Rect rect) {
        return add(role, rect, true);
    }

    /** Adds a plain black-and-white outline, e.g. the window a crop was cut from. */
    public MapPicture frame(Rect rect) {
        Objects.requireNonNull(rect, "rect");
        if (!rect.fits(map)) {
            throw new IllegalArgumentException("frame " + rect + " is off the map " + map);
        }
        frames.add(rect);
        return this;
    }

    /** Adds the three rectangles of a placement. */
    public MapPicture placement(Placement p) {
        Objects.requireNonNull(p, "p");
        return area(Role.ATTACKERS, p.attackers()).area(Role.DEFENDERS, p.defenders()).area(Role.TARGETS, p.targets());
    }

    private MapPicture add(Role role, Rect rect, boolean faint) {
        Objects.requireNonNull(role, "role");
        Objects.requireNonNull(rect, "rect");
        if (!rect.fits(map)) {
            throw new IllegalArgumentException(role.word + "' rectangle " + rect + " is off the map " + map);
        }
        areas.add(new Area(role, rect, faint));
        return this;
    }

    /** The pixels per cell used. */
    public int scale() {
        if (scale > 0) {
            return scale;
        }
        return Math.max(1, Math.min(12, 720 / Math.max(map.width(), map.height())));
    }

    /** The pixel column where cell column 0 starts. */
    public int left() {
        return MARGIN;
    }

    /** The pixel row where cell row 0 starts. */
    public int top() {
        return MARGIN + (title != null ? titleHeight() : 0);
    }

    /** Draws the picture. */
    public BufferedImage image() {
        int s = scale();
        int mapW = map.width() * s;
        int mapH = map.height() * s;
        int width = Math.max(mapW + 2 * MARGIN, legend && !(areas.isEmpty() && frames.isEmpty()) ? 360 : 0);
        List<String[]> legendRows = legend ? legendRows() : List.of();
        int legendH = legendRows.isEmpty() ? 0 : 6 + 18 * legendRows.size();
        int height = top() + mapH + legendH + MARGIN;
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setColor(PAPER);
            g.fillRect(0, 0, width, height);
            drawCells(img, s);
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
            if (s >= 4) {
                g.setColor(GRID);
                for (int x = 10; x < map.width(); x += 10) {
                    g.fillRect(left() + x * s, top(), 1, mapH);
                }
                for (int y = 10; y < map.height(); y += 10) {
                    g.fillRect(left(), top() + y * s, mapW, 1);
                }
            }
            drawAreas(g, s);
            for (Rect f : frames) {
                int[] r = pixels(f, s, 0);
                g.setColor(Color.BLACK);
                g.drawRect(r[0] - 1, r[1] - 1, r[2] + 1, r[3] + 1);
                g.drawRect(r[0] - 2, r[1] - 2, r[2] + 3, r[3] + 3);
                g.setColor(Color.WHITE);
                g.drawRect(r[0], r[1], r[2] - 1, r[3] - 1);
            }
            try {
                drawText(g, s, legendRows, mapH);
            } catch (RuntimeException | LinkageError | InternalError e) {
                // no fonts in this JVM (a bare headless install): the picture stays useful without text
            }
        } finally {
            g.dispose();
        }
        return img;
    }

    /**
     * Writes the picture as PNG through a temporary sibling and a rename, so a reader never sees half a file.
     *
     * @return the image written
     * @throws InputException when the file cannot be written
     */
    public BufferedImage writePng(Path file) {
        Objects.requireNonNull(file, "file");
        BufferedImage img = image();
        AtomicFile.write(file, out -> {
            if (!ImageIO.write(img, "png", out)) {
                throw new IOException("no PNG writer in this JVM");
            }
        });
        return img;
    }

    private void drawCells(BufferedImage img, int s) {
        int x0 = left();
        int y0 = top();
        for (int y = 0; y < map.height(); y++) {
            for (int x = 0; x < map.width(); x++) {
                int c = map.cell(x, y);
                int rgb = colorOf(c).getRGB();
                for (int py = 0; py < s; py++) {
                    for (int px = 0; px < s; px++) {
                        img.setRGB(x0 + x * s + px, y0 + y * s + py, rgb);
                    }
                }
            }
        }
    }

    private Color colorOf(int c) {
        if (terrain == null) {
            return map.isPassable(c) ? FREE : WALL;
        }
        switch (terrain[c]) {
            case 'S':
                return SWAMP;
            case 'T':
                return TREES;
            case 'W':
                return WATER;
            case '@':
            case 'O':
                return WALL;
            default:
                return map.isPassable(c) ? FREE : WALL;
        }
    }

    private void drawAreas(Graphics2D g, int s) {
        int t = Math.max(2, Math.min(5, s / 2 + 1));
        for (Area a : areas) {
            if (a.faint()) {
                g.setColor(withAlpha(a.role().color, 150));
                g.setStroke(new BasicStroke(1f));
                int[] r = pixels(a.rect(), s, 0);
                g.drawRect(r[0], r[1], r[2] - 1, r[3] - 1);
            }
        }
        for (Area a : areas) {
            if (a.faint()) {
                continue;
            }
            int inset = a.role() == Role.DEFENDERS && sharesAttackersRect(a.rect()) ? t : 0;
            int[] r = pixels(a.rect(), s, inset);
            if (inset == 0) {
                g.setColor(withAlpha(a.role().color, 48));
                g.fillRect(r[0], r[1], r[2], r[3]);
            }
            g.setColor(a.role().color);
            for (int i = 0; i < t; i++) {
                g.drawRect(r[0] + i, r[1] + i, r[2] - 1 - 2 * i, r[3] - 1 - 2 * i);
            }
        }
    }

    private boolean sharesAttackersRect(Rect r) {
        for (Area a : areas) {
            if (!a.faint() && a.role() == Role.ATTACKERS && a.rect().equals(r)) {
                return true;
            }
        }
        return false;
    }

    /** x, y, width, height in pixels of a rectangle of cells, shrunk by {@code inset} on every side. */
    private int[] pixels(Rect r, int s, int inset) {
        return new int[] {left() + r.x0() * s + inset, top() + r.y0() * s + inset, r.width() * s - 2 * inset,
            r.height() * s - 2 * inset};
    }

    private List<String[]> legendRows() {
        Set<Role> shown = EnumSet.noneOf(Role.class);
        List<String[]> rows = new ArrayList<>();
        for (Area a : areas) {
            if (!a.faint() && shown.add(a.role())) {
                Rect r = a.rect();
                String text = a.role().word + "' area: x " + r.x0() + "-" + r.x1() + ", y " + r.y0() + "-" + r.y1()
                        + " (" + r.freeCells(map).length + " free cells)";
                boolean faintToo = areas.stream().anyMatch(b -> b.faint() && b.role() == a.role());
                rows.add(new String[] {a.role().name(), faintToo ? text + ", thin: its other positions" : text});
            }
        }
        for (Rect f : frames) {
            rows.add(new String[] {"FRAME", "frame: x " + f.x0() + "-" + f.x1() + ", y " + f.y0() + "-" + f.y1()
                    + " (" + f.width() + " x " + f.height() + ")"});
        }
        return rows;
    }

    private int titleHeight() {
        return 22;
    }

    private void drawText(Graphics2D g, int s, List<String[]> legendRows, int mapH) {
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        if (title != null) {
            g.setColor(INK);
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
            g.drawString(title, left(), MARGIN + 14);
        }
        Font small = new Font(Font.SANS_SERIF, Font.BOLD, 11);
        g.setFont(small);
        FontMetrics fm = g.getFontMetrics();
        if (s >= 3) {
            for (Area a : areas) {
                if (a.faint()) {
                    continue;
                }
                boolean inner = a.role() == Role.DEFENDERS && sharesAttackersRect(a.rect());
                int t = Math.max(2, Math.min(5, s / 2 + 1));
                int[] r = pixels(a.rect(), s, inner ? t : 0);
                int w = fm.stringWidth(a.role().tag) + 6;
                int h = fm.getAscent() + 3;
                int tx = inner ? r[0] + t + w : r[0];
                g.setColor(a.role().color);
                g.fillRect(tx, r[1], w, h);
                g.setColor(Color.WHITE);
                g.drawString(a.role().tag, tx + 3, r[1] + fm.getAscent() + 1);
            }
        }
        int y = top() + mapH + 6;
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        fm = g.getFontMetrics();
        for (String[] row : legendRows) {
            if (row[0].equals("FRAME")) {
                g.setColor(Color.BLACK);
                g.fillRect(left(), y + 3, 14, 11);
                g.setColor(Color.WHITE);
                g.drawRect(left() + 2, y + 5, 9, 6);
            } else {
                g.setColor(Role.valueOf(row[0]).color);
                g.fillRect(left(), y + 3, 14, 11);
            }
            g.setColor(INK);
            g.drawString(row[1], left() + 20, y + fm.getAscent());
            y += 18;
        }
    }

    private static Color withAlpha(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }
}
