package org.areaprotection.grid;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Objects;
import org.areaprotection.InputException;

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

    /**
     * @param name     how the map is called in messages and plan files (usually its file name)
     * @param passable row-major passability, {@code width * height} entries; copied
     * @throws IllegalArgumentException on a non-positive size or an array of the wrong length
     */
    public GridMap(String name, int width, int height, boolean[] passable) {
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
    }

    /** Reads a MovingAI {@code .map} file; see {@link MapFormat}. */
    public static GridMap load(Path file) {
        Objects.requireNonNull(file, "file");
        String text;
        try {
            text = Files.readString(file, java.nio.charset.StandardCharsets.ISO_8859_1);
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
        return MapFormat.parse(file.toString(), file.getFileName().toString(), text);
    }

    /** Parses map text drawn in code; {@code name} appears in error messages. */
    public static GridMap parse(String name, String text) {
        return MapFormat.parse(name, name, text);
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
