package org.areaprotection.render;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.awt.image.IndexColorModel;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.Objects;
import javax.imageio.ImageIO;
import org.areaprotection.AtomicFile;

/**
 * Draws the configuration of a {@link RunScene} after a given step as an indexed-colour picture: the map
 * (walls dark, free cells light), the targets (amber), the defenders' goals (a blue ring, or a pale blue
 * cell when cells are small), the strategy's groups such as bottlenecks (pale green with a dark green
 * outline), attackers (red discs), arrived attackers on their captured targets (dark crimson), defenders
 * (blue squares), and above the map a caption with the step counter, the running score and a legend.
 *
 * <p>Cells are {@code cellSize} pixels square. From 6 pixels up the picture shows shapes, rings and
 * outlines; below that every cell is one flat colour (the same colours, so a 512 x 512 map at 1 pixel
 * per cell still reads). {@link #autoCellSize} picks a size that makes the map about 640 pixels wide.
 *
 * <p>Pictures use the 16-colour palette {@link #palette()} ({@link Ink} lists the entries), contain no
 * system font ({@link Caption} writes with a built-in bitmap font) and are a pure function of the scene, the step and
 * the cell size: the same inputs give the same pixels on every machine. Below 3 pixels per cell, targets
 * and agents get a one-pixel halo over the free cells around them so that they stay visible on large maps.
 *
 * <p>A painter reuses scratch arrays between pictures: use one painter per thread.
 */
public final class RunPainter {
    /** Largest picture drawn, in pixels (width times height); beyond it the caller must choose smaller cells. */
    public static final long MAX_PIXELS = 25_000_000L;
    /** Largest cell size accepted. */
    public static final int MAX_CELL_SIZE = 64;
    /** Cell size from which shapes, rings and outlines are drawn instead of flat colours. */
    static final int DETAIL = 6;

    private final RunScene scene;
    private final int cs;
    private final int mapW;
    private final int mapH;
    private final int width;
    private final int height;
    private final int hudH;
    private final Caption caption;
    private final Raster raster;
    private final boolean detail;
    private final boolean grid;
    private final int inner;     // pixels of a cell inside its grid line
    private final int ringW;
    private final int agentInset;
    private final byte[] base;   // static layer: caption panel, legend, map, targets, goals, groups
    private final boolean halo;
    private final boolean[] isTarget;
    private final int[] occupied; // cell -> stamp of the frame whose agent stands there (painting scratch)
    private int stamp;

    /**
     * @param cellSize pixels per cell side, 1..{@link #MAX_CELL_SIZE}
     * @throws IllegalArgumentException for a bad cell size or a picture above {@link #MAX_PIXELS}
     */
    public RunPainter(RunScene scene, int cellSize) {
        this.scene = Objects.requireNonNull(scene, "scene");
        String tooBig = checkSize(scene.map().width(), scene.map().height(), cellSize);
        if (tooBig != null) {
            throw new IllegalArgumentException(tooBig);
        }
        cs = cellSize;
        mapW = scene.map().width() * cs;
        mapH = scene.map().height() * cs;
        detail = cs >= DETAIL;
        grid = cs >= 8;
        inner = grid ? cs - 1 : cs;
        ringW = cs >= 14 ? 2 : 1;
        agentInset = cs >= 12 ? ringW + 1 : ringW;
        halo = cs < 3;
        isTarget = new boolean[scene.map().cells()];
        for (int t : scene.targets()) {
            isTarget[t] = true;
        }
        occupied = new int[scene.map().cells()];

        caption = new Caption(scene, mapW);
        width = caption.width();
        hudH = caption.height();
        raster = new Raster(width);
        height = hudH + mapH;
        base = new byte[width * height];
        java.util.Arrays.fill(base, 0, width * hudH, Ink.PANEL.index());
        if (width > mapW) {
            for (int y = hudH; y < height; y++) {
                java.util.Arrays.fill(base, y * width + mapW, (y + 1) * width, Ink.PANEL.index());
            }
        }
        caption.drawLegend(base, raster);
        drawStaticMap();
    }

    /**
     * Why a picture of a {@code w} x {@code h} map at {@code cellSize} pixels per cell cannot be drawn,
     * or null if it can.
     */
    public static String checkSize(int w, int h, int cellSize) {
        if (cellSize < 1 || cellSize > MAX_CELL_SIZE) {
            return "cell size " + cellSize + " is outside 1.." + MAX_CELL_SIZE;
        }
        long pixels = (long) w * cellSize * h * cellSize;
        if (pixels > MAX_PIXELS) {
            return "a " + w + " x " + h + " map at " + cellSize + " pixels per cell makes a " + (long) w * cellSize + " x "
                    + (long) h * cellSize + " picture, above the limit of " + MAX_PIXELS + " pixels";
        }
        return null;
    }

    /** A cell size that makes the map about 640 pixels on its longer side: 1 for 512 x 512, 12 at most. */
    public static int autoCellSize(int mapWidth, int mapHeight) {
        int longer = Math.max(mapWidth, mapHeight);
        return Math.max(1, Math.min(12, 640 / Math.max(1, longer)));
    }

    /** The 16-colour palette of every picture, without transparency (see {@link Ink}). */
    public static IndexColorModel palette() {
        return Ink.palette();
    }

    public RunScene scene() {
        return scene;
    }

    public int cellSize() {
        return cs;
    }

    /** Picture width in pixels. */
    public int width() {
        return width;
    }

    /** Picture height in pixels, caption included. */
    public int height() {
        return height;
    }

    /** Height of the caption above the map; map row y starts at pixel row {@code captionHeight() + y * cellSize()}. */
    public int captionHeight() {
        return hudH;
    }

    /** The x pixel at the centre of a cell: inside whatever is drawn on it. */
    public int centreX(int cell) {
        return scene.map().x(cell) * cs + inner / 2;
    }

    /** The y pixel at the centre of a cell. */
    public int centreY(int cell) {
        return hudH + scene.map().y(cell) * cs + inner / 2;
    }

    /** The picture after {@code step} (0 = the start) as a TYPE_BYTE_INDEXED image. */
    public BufferedImage image(int step) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_BYTE_INDEXED, Ink.palette());
        byte[] data = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        paint(step, data);
        return img;
    }

    /** Writes the picture after {@code step} as PNG to the stream. */
    public void writePng(int step, OutputStream out) throws IOException {
        Objects.requireNonNull(out, "out");
        if (!ImageIO.write(image(step), "png", out)) {
            throw new IOException("no PNG writer in this JDK");
        }
    }

    /**
     * Writes the picture after {@code step} as a PNG file, atomically (temporary file, then rename).
     *
     * @throws org.areaprotection.InputException if the file cannot be written
     */
    public void writePng(int step, Path file) {
        scene.checkStep(step);
        AtomicFile.write(file, out -> writePng(step, out));
    }

    /**
     * Paints the picture after {@code step} into {@code pix} ({@code width() * height()} palette indices,
     * row-major).
     */
    void paint(int step, byte[] pix) {
        scene.checkStep(step);
        if (pix.length != base.length) {
            throw new IllegalArgumentException("raster has " + pix.length + " pixels, expected " + base.length);
        }
        System.arraycopy(base, 0, pix, 0, base.length);
        int m = scene.attackers();
        int agents = m + scene.defenders();
        int arrived = 0;
        stamp++;
        for (int i = 0; i < agents; i++) {
            int c = scene.cell(step, i);
            occupied[c] = stamp;
            if (i >= m) {
                raster.defender(pix, cellX(c), cellY(c), inner, agentInset);
            } else if (c == scene.target(i)) {
                arrived++;
                raster.arrived(pix, cellX(c), cellY(c), inner);
            } else {
                raster.attacker(pix, cellX(c), cellY(c), inner, agentInset);
            }
        }
        if (halo) {
            // Second pass, so that no halo covers another agent's own cell.
            for (int i = 0; i < agents; i++) {
                int c = scene.cell(step, i);
                Ink ink = i >= m ? Ink.DEFENDER : c == scene.target(i) ? Ink.CAPTURED : Ink.ATTACKER;
                halo(pix, c, ink, true);
            }
        }
        caption.drawStatus(pix, step, arrived);
    }

    /**
     * Below 3 pixels per cell a lone pixel is hard to see, so targets and agents get a one-pixel halo
     * in their colour over the neighbouring free cells; the halo never covers a wall, a target or (with
     * {@code dynamic}) a cell holding an agent, so every cell still shows its own state.
     */
    private void halo(byte[] pix, int c, Ink ink, boolean dynamic) {
        var map = scene.map();
        int x0 = cellX(c) - 1;
        int y0 = cellY(c) - 1;
        byte v = ink.index();
        for (int py = Math.max(hudH, y0); py <= Math.min(hudH + mapH - 1, y0 + cs + 1); py++) {
            int row = (py - hudH) / cs * map.width();
            for (int px = Math.max(0, x0); px <= Math.min(mapW - 1, x0 + cs + 1); px++) {
                int q = row + px / cs;
                if (q == c || isTarget[q] || !map.isPassable(q) || (dynamic && occupied[q] == stamp)) {
                    continue;
                }
                pix[py * width + px] = v;
            }
        }
    }

    // --- the map ------------------------------------------------------------------------------------

    private int cellX(int c) {
        return scene.map().x(c) * cs;
    }

    private int cellY(int c) {
        return hudH + scene.map().y(c) * cs;
    }

    private void drawStaticMap() {
        var map = scene.map();
        int cells = map.cells();
        boolean[] target = isTarget;
        boolean[] inGroup = new boolean[cells];
        for (int i = 0; i < scene.groupCount(); i++) {
            for (int c : scene.groupView(i)) {
                inGroup[c] = true;
            }
        }
        boolean[] goal = new boolean[cells];
        for (int g : scene.defenderGoals()) {
            goal[g] = true;
        }
        for (int c = 0; c < cells; c++) {
            int x = cellX(c);
            int y = cellY(c);
            if (!map.isPassable(c)) {
                raster.fill(base, x, y, cs, cs, Ink.WALL);
                continue;
            }
            if (grid) {
                raster.fill(base, x, y, cs, cs, Ink.GRID);
            }
            Ink bg = target[c] ? Ink.TARGET : inGroup[c] ? Ink.GROUP : (goal[c] && !detail) ? Ink.GOAL_TINT : Ink.FREE;
            raster.fill(base, x, y, inner, inner, bg);
        }
        if (halo) {
            for (int t : scene.targets()) {
                halo(base, t, Ink.TARGET, false);
            }
        }
        if (!detail) {
            return;
        }
        int edge = ringW;
        for (int c = 0; c < cells; c++) {
            if (goal[c]) {
                int in = inGroup[c] ? edge : 0;
                raster.ring(base, cellX(c) + in, cellY(c) + in, inner - 2 * in, ringW, Ink.GOAL);
            }
        }
        int w = map.width();
        for (int c = 0; c < cells; c++) {
            if (!inGroup[c]) {
                continue;
            }
            int x = cellX(c);
            int y = cellY(c);
            int cx = map.x(c);
            int cy = map.y(c);
            if (cy == 0 || !inGroup[c - w]) {
                raster.fill(base, x, y, inner, edge, Ink.GROUP_EDGE);
            }
            if (cy == map.height() - 1 || !inGroup[c + w]) {
                raster.fill(base, x, y + inner - edge, inner, edge, Ink.GROUP_EDGE);
            }
            if (cx == 0 || !inGroup[c - 1]) {
                raster.fill(base, x, y, edge, inner, Ink.GROUP_EDGE);
            }
            if (cx == w - 1 || !inGroup[c + 1]) {
                raster.fill(base, x + inner - edge, y, edge, inner, Ink.GROUP_EDGE);
            }
        }
    }
}
