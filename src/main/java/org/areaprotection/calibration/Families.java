package org.areaprotection.calibration;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.Houses;
import org.areaprotection.scenario.MapWindow;
import org.areaprotection.sim.Placement;

/**
 * Families of candidate maps: the square windows of a large map (each in up to 8 orientations), a list
 * of map files, or variants of the house of orthogonal rooms and ruins.
 */
public final class Families {
    /** Most candidates one family may hold. */
    public static final int MAX_CANDIDATES = 100_000;
    /** The 8 orientations' names: r0..r3 turn a quarter clockwise per step; m0..m3 mirror (left-right) first. */
    static final String[] TRANSFORMS = MapWindow.TRANSFORMS;

    private Families() {
    }

    /**
     * The {@code size x size} windows of {@code source} whose top-left corner (x0, y0) lies in the region
     * {@code [rx0, rx1] x [ry0, ry1]} on a grid of step {@code stride} from (rx0, ry0), each in the
     * orientations given (indices into {@link #TRANSFORMS}). Windows that reach past the map are left out.
     * Labels are {@code NAME-xX0-yY0-T}. Cost: O(candidates x size^2).
     *
     * @throws InputException for a size or stride below 1, no orientation, an empty region, or
     *                        more than {@link #MAX_CANDIDATES} candidates
     */
    public static List<Candidate> windows(GridMap source, String name, int size, int stride, int[] region, List<Integer> orientations) {
        return windows(source, name, name, size, stride, region, orientations);
    }

    /**
     * As {@link #windows(GridMap, String, int, int, int[], List)}, with {@code what} naming the source in
     * the candidates' descriptions (e.g. {@code darkforest.map reduced 4:1}).
     */
    public static List<Candidate> windows(GridMap source, String name, String what, int size, int stride, int[] region,
            List<Integer> orientations) {
        Objects.requireNonNull(source, "source");
        if (size < 1 || size > Math.min(source.width(), source.height())) {
            throw new InputException("--size " + size + ": must be 1.." + Math.min(source.width(), source.height()) + " for " + name);
        }
        if (stride < 1) {
            throw new InputException("--stride " + stride + ": must be at least 1");
        }
        if (orientations.isEmpty()) {
            throw new InputException("--orientations: none given");
        }
        int rx0 = region == null ? 0 : region[0];
        int ry0 = region == null ? 0 : region[1];
        int rx1 = Math.min(region == null ? Integer.MAX_VALUE : region[2], source.width() - size);
        int ry1 = Math.min(region == null ? Integer.MAX_VALUE : region[3], source.height() - size);
        if (rx0 < 0 || ry0 < 0 || rx0 > rx1 || ry0 > ry1) {
            throw new InputException("--region: no " + size + "x" + size + " window of " + name + " (" + source.width() + "x"
                    + source.height() + ") has its top-left corner there");
        }
        long count = (long) ((rx1 - rx0) / stride + 1) * ((ry1 - ry0) / stride + 1) * orientations.size();
        if (count > MAX_CANDIDATES) {
            throw new InputException("the windows are " + count + " candidates, more than " + MAX_CANDIDATES + ": raise --stride or narrow --region");
        }
        List<Candidate> out = new ArrayList<>();
        for (int y0 = ry0; y0 <= ry1; y0 += stride) {
            for (int x0 = rx0; x0 <= rx1; x0 += stride) {
                for (int t : orientations) {
                    String label = name + "-x" + x0 + "-y" + y0 + "-" + TRANSFORMS[t];
                    out.add(new Candidate(label, window(source, label, x0, y0, size, t),
                            what + " window at x " + x0 + ", y " + y0 + ", " + size + "x" + size + ", " + describe(t)));
                }
            }
        }
        return out;
    }

    /**
     * The map reduced {@code factor}:1, as a coarser drawing of the same land: cell (x, y) of the result
     * stands for the block of columns {@code floor(x * factor) .. floor((x + 1) * factor) - 1} and the rows
     * likewise, and is passable when at least half of the block is (so a 2-cell lane through a 4:1 block
     * survives, a single free cell in a forest does not). The factor is given in hundredths ({@code 400} is
     * 4:1, {@code 512} brings 512 cells to 100), so the blocks are exact; for a whole factor every block is
     * {@code factor x factor}. The result is {@code floor(width / factor) x floor(height / factor)}; rows and
     * columns that do not fill a block are left out. Factor 100 returns the source. Cost: O(source cells).
     *
     * @throws InputException for a factor below 1:1 or one that leaves fewer than one cell
     */
    public static GridMap reduced(GridMap source, int hundredths) {
        return reduced(source, hundredths, MapWindow.HALF_FREE);
    }

    /**
     * As {@link #reduced(GridMap, int)}, a block passable when at least {@code freePercent} percent of it is
     * (50: at least half; 1: any free cell, the most open drawing; 100: all of it). The name gains
     * {@code -fP} unless the share is {@link MapWindow#HALF_FREE}. Factor 100 returns the source whatever the share.
     *
     * @throws InputException as {@link #reduced(GridMap, int)}, and for a share outside 1..100
     */
    public static GridMap reduced(GridMap source, int hundredths, int freePercent) {
        Objects.requireNonNull(source, "source");
        if (freePercent < 1 || freePercent > 100) {
            throw new InputException("--free " + freePercent + ": must be 1..100 (the percent of a block's cells that must be free)");
        }
        int w = (int) (source.width() * 100L / Math.max(1, hundredths));
        int h = (int) (source.height() * 100L / Math.max(1, hundredths));
        if (hundredths < 100 || w < 1 || h < 1) {
            throw new InputException("--scale " + scaleText(hundredths) + ": must be 1 or more and leave a cell of " + source.name());
        }
        if (hundredths == 100) {
            return source;
        }
        return GridMap.fromRows(source.name() + reducedSuffix(hundredths, freePercent), MapWindow.reducedRows(source, hundredths, freePercent));
    }

    /**
     * What a map's name gains when it is reduced ({@link #reduced(GridMap, int, int)}) and so what the
     * candidates' labels carry: {@code -sK}, and {@code -fP} unless the share is {@link MapWindow#HALF_FREE};
     * nothing at factor 100, which leaves the map as it is.
     */
    public static String reducedSuffix(int hundredths, int freePercent) {
        if (hundredths == 100) {
            return "";
        }
        return "-s" + scaleText(hundredths) + (freePercent == MapWindow.HALF_FREE ? "" : "-f" + freePercent);
    }

    /** A factor in hundredths as typed: {@code 4}, {@code 5.12}, {@code 4.5}. */
    public static String scaleText(int hundredths) {
        String whole = Integer.toString(hundredths / 100);
        int frac = hundredths % 100;
        return frac == 0 ? whole : whole + "." + (frac % 10 == 0 ? Integer.toString(frac / 10) : String.format(java.util.Locale.ROOT, "%02d", frac));
    }

    /**
     * A factor as typed ({@code 4}, {@code 5.12}: at most two decimals) in hundredths.
     *
     * @throws InputException for anything else
     */
    public static int scale(String text) {
        String t = text.trim();
        if (!t.matches("[0-9]{1,4}(\\.[0-9]{1,2})?")) {
            throw new InputException("--scale " + text + ": expected factors such as 4 or 5.12 (at most two decimals)");
        }
        int dot = t.indexOf('.');
        if (dot < 0) {
            return Integer.parseInt(t) * 100;
        }
        String frac = (t.substring(dot + 1) + "0").substring(0, 2);
        return Integer.parseInt(t.substring(0, dot)) * 100 + Integer.parseInt(frac);
    }

    /**
     * The candidates with their maps' pockets closed ({@link MapWindow#closedRows}: free cells outside
     * each map's largest component blocked), labels and rectangles kept, {@code ", pockets closed"} added
     * to the descriptions; candidates already one component are returned as they are.
     */
    public static List<Candidate> closePockets(List<Candidate> family) {
        List<Candidate> out = new ArrayList<>();
        for (Candidate k : family) {
            GridMap closed = GridMap.fromRows(k.label(), MapWindow.closedRows(k.map()));
            out.add(closed.freeCells() == k.map().freeCells() ? k
                    : new Candidate(k.label(), closed, k.description() + ", pockets closed", k.areas()));
        }
        return out;
    }

    /**
     * One window: cell (x, y) of the result is the cell of the {@code size x size} window at (x0, y0) that
     * transform {@code t} brings there. {@code r1} turns the window a quarter clockwise; {@code m0} mirrors
     * it left to right; {@code mK} is {@code m0} then {@code rK}.
     */
    static GridMap window(GridMap source, String label, int x0, int y0, int size, int t) {
        boolean[] passable = new boolean[size * size];
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                int uv = MapWindow.source(x, y, size, t);
                passable[y * size + x] = source.isPassable(x0 + uv % size, y0 + uv / size);
            }
        }
        return new GridMap(label, size, size, passable);
    }

    /**
     * Orientations as typed: {@code 1} (only r0), {@code 8} (all), or names of {@link #TRANSFORMS} such as
     * {@code r0,m2}.
     *
     * @throws InputException for anything else or a name given twice
     */
    public static List<Integer> orientations(String text) {
        if (text.trim().equals("1")) {
            return List.of(0);
        }
        if (text.trim().equals("8")) {
            return List.of(0, 1, 2, 3, 4, 5, 6, 7);
        }
        List<Integer> out = new ArrayList<>();
        for (String s : text.split(",", -1)) {
            int t = List.of(TRANSFORMS).indexOf(s.trim());
            if (t < 0 || out.contains(t)) {
                throw new InputException("--orientations " + text + ": expected 1, 8 or distinct names among "
                        + String.join(",", TRANSFORMS));
            }
            out.add(t);
        }
        return out;
    }

    private static String describe(int t) {
        String turn = (t % 4 == 0 ? "not turned" : "turned " + (t % 4) * 90 + " degrees clockwise");
        return t >= 4 ? "mirrored left-right, " + turn : turn;
    }

    /**
     * Map files as candidates, labelled by their file names without {@code .map} (which must differ).
     *
     * @throws InputException for an empty list, a file that cannot be read, or two files of one name
     */
    public static List<Candidate> files(List<Path> files) {
        if (files.isEmpty()) {
            throw new InputException("--files: the family is empty");
        }
        List<Candidate> out = new ArrayList<>();
        Set<String> labels = new LinkedHashSet<>();
        for (Path f : files) {
            String label = f.getFileName().toString().replaceFirst("\\.map$", "").replaceAll("[^A-Za-z0-9._+-]", "_");
            if (!labels.add(label)) {
                throw new InputException("--files: two files are named " + label + "; candidates need distinct names");
            }
            GridMap m = GridMap.load(f);
            out.add(new Candidate(label, m, "file " + f));
        }
        return out;
    }

    /**
     * The house of {@code orthogonal-rooms} and {@code ruins} with doors of each width given, intact
     * ({@code house-dW}) and, if {@code damage} says so, damaged ({@code ruins-dW}) too: {@code none},
     * {@code ruins} or {@code both}. The scenario's rectangles everywhere.
     *
     * @throws InputException for no width, a width outside 1..{@link Houses#MAX_DOOR_WIDTH}, or another damage
     */
    public static List<Candidate> houses(List<Integer> doorWidths, String damage) {
        return houses(doorWidths, damages(damage), List.of(), null);
    }

    /**
     * The damages as typed: {@code none}, {@code ruins}, {@code holes}, {@code both} (none and ruins),
     * {@code all}, or a list of the first three such as {@code none,holes}.
     *
     * @throws InputException for anything else or a damage given twice
     */
    public static List<Houses.Damage> damages(String text) {
        String t = text.trim();
        if (t.equals("both")) {
            return List.of(Houses.Damage.NONE, Houses.Damage.RUINS);
        }
        if (t.equals("all")) {
            return List.of(Houses.Damage.values());
        }
        List<Houses.Damage> out = new ArrayList<>();
        for (String s : t.split(",", -1)) {
            Houses.Damage d = switch (s.trim()) {
                case "none" -> Houses.Damage.NONE;
                case "ruins" -> Houses.Damage.RUINS;
                case "holes" -> Houses.Damage.HOLES;
                default -> null;
            };
            if (d == null || out.contains(d)) {
                throw new InputException("--damage " + text + ": expected none, ruins or both, holes, all, or distinct names such as none,holes");
            }
            out.add(d);
        }
        return out;
    }

    /**
     * The house with doors of each width, each damage, and, when {@code rooms} is not empty, the defenders
     * of the {@code separated} placement in each of those rooms of {@link Houses#ROOMS} (the attackers' and
     * targets' rectangles of {@code separated} as given). Labels: {@code house-dW}, {@code ruins-dW},
     * {@code holes-dW} for the damages, then {@code -sR} for room R. Damage varies slowest, then width, then room.
     *
     * @param separated the scenario's {@code separated} rectangles, needed when {@code rooms} is not empty
     * @throws InputException for no width, no damage, a width outside 1..{@link Houses#MAX_DOOR_WIDTH}, an
     *                        unknown or repeated room, rooms without {@code separated} rectangles, or more
     *                        than {@link #MAX_CANDIDATES} candidates
     */
    public static List<Candidate> houses(List<Integer> doorWidths, List<Houses.Damage> damages, List<String> rooms, Placement separated) {
        if (doorWidths.isEmpty() || damages.isEmpty()) {
            throw new InputException("--house: the family is empty");
        }
        for (int w : doorWidths) {
            if (w < 1 || w > Houses.MAX_DOOR_WIDTH) {
                throw new InputException("--house " + w + ": door widths are 1.." + Houses.MAX_DOOR_WIDTH);
            }
        }
        Set<String> seen = new LinkedHashSet<>();
        for (String r : rooms) {
            if (!Houses.ROOMS.containsKey(r) || !seen.add(r)) {
                throw new InputException("--rooms " + String.join(",", rooms) + ": expected distinct rooms among "
                        + String.join(",", Houses.ROOMS.keySet()));
            }
        }
        if (!rooms.isEmpty() && separated == null) {
            throw new InputException("--rooms: the map has no separated placement whose defenders could move");
        }
        if ((long) doorWidths.size() * damages.size() * Math.max(1, rooms.size()) > MAX_CANDIDATES) {
            throw new InputException("--house: more than " + MAX_CANDIDATES + " candidates");
        }
        List<Candidate> out = new ArrayList<>();
        for (Houses.Damage d : damages) {
            String kind = d.name().toLowerCase(java.util.Locale.ROOT);
            String prefix = d == Houses.Damage.NONE ? "house" : kind;
            String what = switch (d) {
                case NONE -> "orthogonal rooms";
                case RUINS -> "ruins";
                case HOLES -> "holed house (the ruins' holes, nothing shifted)";
            };
            for (int w : doorWidths) {
                GridMap map = Houses.map(prefix + "-d" + w, w, d);
                String base = what + " (MapMaker's house) with " + w + "-cell doors";
                if (rooms.isEmpty()) {
                    out.add(new Candidate(prefix + "-d" + w, map, base));
                }
                for (String r : rooms) {
                    Rect room = Houses.ROOMS.get(r);
                    out.add(new Candidate(prefix + "-d" + w + "-s" + r, map, base + ", separated defenders in room " + r + " ("
                            + room.x0() + "," + room.y0() + "," + room.x1() + "," + room.y1() + ")",
                            Map.of("separated", new Placement(separated.attackers(), room, separated.targets()))));
                }
            }
        }
        return out;
    }
}
