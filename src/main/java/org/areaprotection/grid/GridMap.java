package org.areaprotection.grid;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.areaprotection.InputException;
import org.areaprotection.TextFiles;

/**
 * A 4-connected grid map: which cells are passable, nothing else. Immutable and safe to share between
 * threads and runs.
 *
 * <p>A cell is the int {@code y * width + x} where x is the column and y the row, (0, 0) the top-left
 * corner (the MovingAI convention). Passability is one primitive array, so neighbour tests in the search
 * loops cost an array load. Every move costs 1.
 *
 * <p>Each map owns a cache of BFS distance fields per goal ({@link #distances()}), shared by every run
 * on the map: the exact obstacle-only distance is both A*'s heuristic and the strategies' metric. It also
 * owns a thread-safe pool of per-cell scratch arrays ({@link #scratch()}) that runs borrow and give back,
 * so that a run on a large map does not allocate O(cells) each time. Neither changes what a map is: both
 * hold only values derived from its passability or state restored after use.
 */
public final class GridMap {
    private final String name;
    private final int width;
    private final int height;
    private final boolean[] passable;
    private final int freeCells;
    private final DistanceFields distances;
    private final ScratchPool scratch = new ScratchPool();
    private final char[] terrain;

    /**
     * @param name     how the map is called in messages and plan files (usually its file name)
     * @param passable row-major passability, {@code width * height} entries; copied
     * @throws IllegalArgumentException on a non-positive size or an array of the wrong length
     */
    public GridMap(String name, int width, int height, boolean[] passable) {
        this(name, width, height, passable, null);
    }

    /** @param terrain the file's character per cell (kept, not copied), or null: {@code .} and {@code @} */
    GridMap(String name, int width, int height, boolean[] passable, char[] terrain) {
        this.name = Objects.requireNonNull(name, "name");
        Objects.requireNonNull(passable, "passable");
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("map size must be positive, got " + width + " x " + height);
        }
        if ((long) width * height > Integer.MAX_VALUE / 4) {
            throw new IllegalArgumentException("map too large: " + width + " x " + height);
        }
        if (passable.length != width * height) {
            throw new IllegalArgumentException("passable has " + passable.length + " entries, expected " + width * height);
        }
        this.width = width;
        this.height = height;
        this.passable = passable.clone();
        int free = 0;
        for (boolean p : passable) {
            if (p) {
                free++;
            }
        }
        this.freeCells = free;
        this.distances = new DistanceFields(this);
        this.terrain = terrain;
        if (terrain != null && terrain.length != passable.length) {
            throw new IllegalArgumentException("terrain has " + terrain.length + " entries, expected " + passable.length);
        }
    }

    /**
     * Reads a map file: a MovingAI {@code .map} (see {@link MapFormat}) or the grid of a file in the 2017
     * prototype's form (see {@link PrototypeGrid}), named after the file.
     *
     * @throws InputException naming the file, line and column of the first problem
     */
    public static GridMap load(Path file) {
        Objects.requireNonNull(file, "file");
        Path fileName = file.getFileName();
        return read(file.toString(), fileName == null ? file.toString() : fileName.toString(),
                TextFiles.readLines(file, StandardCharsets.ISO_8859_1));
    }

    /** Parses map text drawn in code; {@code name} appears in error messages. */
    public static GridMap parse(String name, String text) {
        return read(name, name, TextFiles.lines(text));
    }

    /**
     * Parses the lines of a map file (line ends removed) in the first format that recognises them.
     *
     * @param file the file in messages
     * @param name the map's name
     * @throws InputException naming the file, line and column of the first problem
     */
    public static GridMap read(String file, String name, List<String> lines) {
        Objects.requireNonNull(lines, "lines");
        for (MapReader format : MapReader.FORMATS) {
            if (format.reads(lines)) {
                return format.read(file, name, lines);
            }
        }
        throw new IllegalStateException("no map format reads " + file); // MovingAI reads any lines
    }

    /**
     * A map from rows of characters without the MovingAI header, handy in tests:
     * {@code GridMap.fromRows("t", "..@", "...")}. Same characters as the file format.
     */
    public static GridMap fromRows(String name, String... rows) {
        return MapFormat.fromRows(name, rows);
    }

    public String name() {
        return name;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Number of cells, {@code width * height}: the size of every per-cell array. */
    public int cells() {
        return passable.length;
    }

    public int freeCells() {
        return freeCells;
    }

    public int cell(int x, int y) {
        return y * width + x;
    }

    public int x(int cell) {
        return cell % width;
    }

    public int y(int cell) {
        return cell / width;
    }

    public boolean inside(int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height;
    }

    public boolean isPassable(int cell) {
        return passable[cell];
    }

    /**
     * The cell's character in the file it was read from ({@code T} trees, {@code W} water, ...), to draw
     * terrain apart; {@code .} or {@code @} for maps made from a passability array.
     */
    public char terrain(int cell) {
        return terrain != null ? terrain[cell] : passable[cell] ? '.' : '@';
    }

    /** Every cell's {@link #terrain(int)}, in cell order; a copy. */
    public char[] terrain() {
        char[] out = new char[passable.length];
        for (int c = 0; c < out.length; c++) {
            out[c] = terrain(c);
        }
        return out;
    }

    public boolean isPassable(int x, int y) {
        return inside(x, y) && passable[y * width + x];
    }

    /**
     * Writes the passable 4-neighbours of {@code cell} into {@code out} (length at least 4) in the fixed
     * order up, left, right, down and returns how many there are. No allocation.
     */
    public int neighbours(int cell, int[] out) {
        int n = 0;
        int x = cell % width;
        if (cell >= width && passable[cell - width]) {
            out[n++] = cell - width;
        }
        if (x > 0 && passable[cell - 1]) {
            out[n++] = cell - 1;
        }
        if (x < width - 1 && passable[cell + 1]) {
            out[n++] = cell + 1;
        }
        if (cell + width < passable.length && passable[cell + width]) {
            out[n++] = cell + width;
        }
        return n;
    }

    /** True when the two cells share an edge. */
    public boolean adjacent(int a, int b) {
        int d = Math.abs(a - b);
        return d == width || (d == 1 && Math.min(a, b) % width != width - 1);
    }

    public int manhattan(int a, int b) {
        return Math.abs(a % width - b % width) + Math.abs(a / width - b / width);
    }

    /** The per-goal BFS distance fields of this map. */
    public DistanceFields distances() {
        return distances;
    }

    /** Reusable per-cell scratch of runs on this map (see {@link ScratchPool}). */
    public ScratchPool scratch() {
        return scratch;
    }

    /** {@code (x,y)} as in plan files and messages. */
    public String format(int cell) {
        return "(" + x(cell) + "," + y(cell) + ")";
    }

    /** A copy of the passability array (row-major). */
    public boolean[] passability() {
        return passable.clone();
    }

    @Override
    public String toString() {
        return name + " (" + width + " x " + height + ", " + freeCells + " free)";
    }
}
