package org.areaprotection.scenario;

import org.areaprotection.TextFiles;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;

/**
 * Writes the five maps of the experiments into {@code maps/} (docs/model.md §6): the three this project draws
 * itself ({@code empty}, {@code orthogonal-rooms}, {@code ruins}) and the two crops of MovingAI maps
 * ({@code dark-forest} from {@code darkforest.map}, {@code waterfront} from {@code mysticisles.map}).
 * The committed files are this class's output; a test checks that they still are, so the drawings can
 * only change here, in the open.
 *
 * <p>Run it from the repository root to regenerate them:
 * <pre>{@code java -cp target/area-protection.jar org.areaprotection.scenario.MapMaker maps}</pre>
 *
 * <p>The house of orthogonal rooms is 71 columns x 61 rows with an outer wall, the size of the authors'
 * prototype map (docs/model.md §6): eight rooms and a hall, the corner rooms 20 x 20 inside so that they hold
 * 20 x 20 rectangles (the size of the prototype's dark-forest rectangles; its 15 x 15 ones packed 200
 * agents into 225 cells and jammed the doors). Every wall is a straight axis-aligned piece and every door
 * a gap of 3 cells in it. Ruins is the same house after damage: holes, wall pieces shifted out of line by one or two
 * cells, pieces fallen into the rooms, rubble. Both are drawn from the lists below, not at random.
 */
final class MapMaker {
    /** Size of the house maps. */
    static final int HOUSE_WIDTH = 71;
    static final int HOUSE_HEIGHT = 61;
    /** Size of the empty map: wide enough for the two sweeps of docs/model.md §6 / the paper's empty-map figures. */
    static final int EMPTY_WIDTH = 150;
    static final int EMPTY_HEIGHT = 50;

    /**
     * A crop of a MovingAI map: the source file in maps/movingai/, the factor it is first reduced by (in
     * hundredths, {@link MapWindow#reducedRows}; 100: not reduced), the top-left cell and the size in the
     * reduced map, and the orientation it is cut out in ({@link MapWindow#TRANSFORMS}; a turned or mirrored
     * crop is square). With {@code closePockets}, free cells outside the crop's largest 4-connected component
     * are blocked (as the commonest obstacle character of the crop), so that the map is one component.
     */
    record Crop(String name, String source, int scale, int x0, int y0, int width, int height, int transform, boolean closePockets) {
        Crop(String name, String source, int x0, int y0, int width, int height) {
            this(name, source, 100, x0, y0, width, height, 0, false);
        }
    }

    /**
     * The two crops, chosen by {@code calibrate} against the paper's random and greedy columns (see
     * maps/README.md and results/calibration.md): the dark forest reduced 4.8:1 with its pockets closed, and a
     * mirrored window of Mystic Isles for the waterfront (a substitute).
     */
    static final List<Crop> CROPS = List.of(
            new Crop("dark-forest", "darkforest.map", 480, 0, 6, 100, 100, 0, true),
            new Crop("waterfront", "mysticisles.map", 100, 96, 192, 100, 100, 4, false));

    // Rectangles as x0, y0, x1, y1 (inclusive; x = column, y = row). Rooms: A B C at the top (rows 1-20),
    // the hall (rows 22-25), D E in the middle (rows 27-37), F G J at the bottom (rows 39-59).
    private static final int[][] HOUSE_WALLS = {
        {0, 0, 70, 0}, {0, 60, 70, 60}, {0, 0, 0, 60}, {70, 0, 70, 60}, // outer walls
        {0, 21, 70, 21}, {21, 0, 21, 21}, {45, 0, 45, 21}, // A | B | C, and the hall's north wall
        {0, 26, 70, 26}, // the hall's south wall
        {31, 26, 31, 38}, {0, 38, 70, 38}, // D | E
        {25, 38, 25, 60}, {48, 38, 48, 60}, // F | G | J
    };
    private static final int[][] HOUSE_DOORS = {
        {21, 9, 21, 11}, {9, 21, 11, 21}, {30, 21, 32, 21}, {45, 14, 45, 16}, {58, 21, 60, 21}, // A-B, A B C to the hall, B-C
        {14, 26, 16, 26}, {52, 26, 54, 26}, {31, 31, 31, 33}, // hall to D and E, D-E
        {6, 38, 8, 38}, {37, 38, 39, 38}, {62, 38, 64, 38}, // D-F, E-G, E-J
        {25, 50, 25, 52}, {48, 46, 48, 48}, // F-G, G-J
    };
    /** Ruins, first: wall cells that are gone (holes, and the old place of every shifted piece). */
    private static final int[][] RUIN_CLEARED = {
        {21, 3, 21, 4}, {21, 14, 21, 20}, // A|B: a hole; the lower piece shifted
        {33, 21, 44, 21}, {16, 21, 17, 21}, {46, 21, 50, 21}, // the hall's north wall
        {45, 4, 45, 6}, // B|C: a hole
        {20, 26, 30, 26}, {44, 26, 45, 26}, // the hall's south wall
        {31, 27, 31, 30}, // D|E: the upper piece shifted
        {10, 38, 20, 38}, {43, 38, 43, 38}, {65, 38, 66, 38}, {50, 38, 56, 38}, // the wall above F G J
        {48, 53, 48, 59}, {48, 41, 48, 41}, // G|J
        {25, 42, 25, 43}, // F|G: a hole
    };
    /** Ruins, then: the shifted and fallen pieces and the rubble. */
    private static final int[][] RUIN_PLACED = {
        {22, 15, 22, 20}, // A|B lower piece, one cell east
        {34, 22, 43, 22}, // hall north wall piece, one cell south
        {47, 23, 48, 23}, {50, 24, 50, 24}, // rubble of the broken hall wall
        {20, 28, 29, 28}, // hall south wall piece, two cells south
        {32, 27, 32, 29}, // D|E upper piece, one cell east
        {11, 39, 19, 39}, // D|F piece, one cell south
        {66, 41, 66, 41}, {61, 55, 62, 55}, // rubble in J
        {50, 36, 56, 36}, // E|J piece, two cells north
        {46, 54, 46, 59}, // G|J lower piece, two cells west
        {8, 31, 9, 32}, {38, 30, 39, 30}, {58, 32, 58, 33}, {35, 47, 36, 47}, {14, 51, 14, 52},
        {62, 8, 63, 9}, {27, 24, 28, 24}, {55, 14, 55, 14}, // rubble
    };

    private MapMaker() {
    }

    /** The empty map as MovingAI text. */
    public static String empty() {
        char[][] g = grid(EMPTY_WIDTH, EMPTY_HEIGHT, '.');
        return format(g);
    }

    /** Orthogonal rooms (the paper's first non-empty map, as drawn here) as MovingAI text. */
    public static String orthogonalRooms() {
        return house(DOOR_WIDTH, false);
    }

    /** Ruins (the same house, damaged) as MovingAI text. */
    public static String ruins() {
        return house(DOOR_WIDTH, true);
    }

    /** The width of every door of the committed house and ruins. */
    static final int DOOR_WIDTH = 3;
    /** The widest door {@link #house(int, boolean)} draws (wider ones would reach the walls across). */
    static final int MAX_DOOR_WIDTH = 7;

    /**
     * The house with every door {@code doorWidth} cells wide (centred where the 3-cell door is), damaged
     * as ruins or not; {@code house(3, false)} is orthogonal rooms, {@code house(3, true)} ruins.
     *
     * @throws IllegalArgumentException for a width outside 1..{@link #MAX_DOOR_WIDTH}
     */
    static String house(int doorWidth, boolean ruined) {
        return house(doorWidth, ruined ? Houses.Damage.RUINS : Houses.Damage.NONE);
    }

    /**
     * The house with every door {@code doorWidth} cells wide (centred where the 3-cell door is) and the
     * damage given: none, the ruins' (holes, shifted and fallen pieces, rubble) or the ruins' holes alone
     * (every cleared cell of the ruins open, nothing shifted or fallen).
     *
     * @throws IllegalArgumentException for a width outside 1..{@link #MAX_DOOR_WIDTH}
     */
    static String house(int doorWidth, Houses.Damage damage) {
        if (doorWidth < 1 || doorWidth > MAX_DOOR_WIDTH) {
            throw new IllegalArgumentException("door width must be 1.." + MAX_DOOR_WIDTH + ", got " + doorWidth);
        }
        Objects.requireNonNull(damage, "damage");
        char[][] g = grid(HOUSE_WIDTH, HOUSE_HEIGHT, '.');
        paint(g, HOUSE_WALLS, '@');
        for (int[] d : HOUSE_DOORS) {
            boolean vertical = d[0] == d[2];
            int centre = vertical ? (d[1] + d[3]) / 2 : (d[0] + d[2]) / 2;
            int from = centre - (doorWidth - 1) / 2;
            int to = centre + doorWidth / 2;
            paint(g, new int[][] {vertical ? new int[] {d[0], from, d[0], to} : new int[] {from, d[1], to, d[1]}}, '.');
        }
        if (damage != Houses.Damage.NONE) {
            paint(g, RUIN_CLEARED, '.');
        }
        if (damage == Houses.Damage.RUINS) {
            paint(g, RUIN_PLACED, '@');
        }
        return format(g);
    }

    /**
     * The rows {@code y0 .. y0+height-1}, columns {@code x0 .. x0+width-1} of a MovingAI map text, cut out
     * character for character under a new header.
     *
     * @throws InputException when the text is not a map of at least that size
     */
    public static String crop(String source, String text, int x0, int y0, int width, int height) {
        return crop(source, text, x0, y0, width, height, 0);
    }

    /**
     * As {@link #crop(String, String, int, int, int, int)}, then turned or mirrored: {@code transform} is an
     * index into {@link MapWindow#TRANSFORMS}, cell (x, y) of the result being cell
     * {@link MapWindow#source} of the crop; the characters are kept.
     *
     * @throws InputException when the text is not a map of at least that size
     * @throws IllegalArgumentException for a transform outside 0..7, or a turned crop that is not square
     */
    public static String crop(String source, String text, int x0, int y0, int width, int height, int transform) {
        if (transform != 0) {
            if (width != height || transform < 0 || transform >= MapWindow.TRANSFORMS.length) {
                throw new IllegalArgumentException("a crop in orientation " + transform + " must be square, got " + width + "x" + height);
            }
            List<String> rows = crop(source, text, x0, y0, width, height, 0).lines().skip(4).toList();
            char[][] g = new char[height][width];
            for (int y = 0; y < height; y++) {
                for (int x = 0; x < width; x++) {
                    int uv = MapWindow.source(x, y, width, transform);
                    g[y][x] = rows.get(uv / width).charAt(uv % width);
                }
            }
            return format(g);
        }
        Objects.requireNonNull(text, "text");
        List<String> lines = text.lines().toList();
        if (lines.size() < 4 || !lines.get(3).trim().equals("map")) {
            throw InputException.at(source, 4, 0, "expected the MovingAI header (type, height, width, map)");
        }
        StringBuilder sb = header(width, height);
        for (int y = y0; y < y0 + height; y++) {
            int lineNo = 4 + y;
            if (y < 0 || lineNo >= lines.size() || x0 < 0 || lines.get(lineNo).length() < x0 + width) {
                throw InputException.at(source, lineNo + 1, 0, "crop " + x0 + "," + y0 + " " + width + "x" + height
                        + " reaches past the map");
            }
            sb.append(lines.get(lineNo), x0, x0 + width).append('\n');
        }
        return sb.toString();
    }

    /** The map text with its pockets closed ({@link MapWindow#closedRows}). */
    static String closePockets(String name, String text) {
        return format(java.util.Arrays.stream(MapWindow.closedRows(org.areaprotection.grid.GridMap.parse(name, text)))
                .map(String::toCharArray).toArray(char[][]::new));
    }

    /** Every map this class makes: file name in maps/ and its text. */
    static List<String[]> all(Path movingAiDir) {
        List<String[]> out = new java.util.ArrayList<>();
        out.add(new String[] {"empty.map", empty()});
        out.add(new String[] {"orthogonal-rooms.map", orthogonalRooms()});
        out.add(new String[] {"ruins.map", ruins()});
        for (Crop c : CROPS) {
            Path src = movingAiDir.resolve(c.source());
            String text = TextFiles.read(src, StandardCharsets.ISO_8859_1);
            if (c.scale() != 100) {
                text = format(java.util.Arrays.stream(MapWindow.reducedRows(org.areaprotection.grid.GridMap.parse(src.toString(), text),
                        c.scale())).map(String::toCharArray).toArray(char[][]::new));
            }
            String cut = crop(src.toString(), text, c.x0(), c.y0(), c.width(), c.height(), c.transform());
            out.add(new String[] {c.name() + ".map", c.closePockets() ? closePockets(c.name(), cut) : cut});
        }
        return out;
    }

    /** Writes the five maps into the folder given (default {@code maps}); reads the crops from its movingai/. */
    public static void main(String[] args) {
        Path dir = Path.of(args.length > 0 ? args[0] : "maps");
        for (String[] m : all(dir.resolve("movingai"))) {
            AtomicFile.writeText(dir.resolve(m[0]), m[1]);
            System.out.println("wrote " + dir.resolve(m[0]));
        }
    }

    private static char[][] grid(int width, int height, char c) {
        char[][] g = new char[height][width];
        for (char[] row : g) {
            Arrays.fill(row, c);
        }
        return g;
    }

    private static void paint(char[][] g, int[][] rects, char c) {
        for (int[] r : rects) {
            for (int y = r[1]; y <= r[3]; y++) {
                for (int x = r[0]; x <= r[2]; x++) {
                    g[y][x] = c;
                }
            }
        }
    }

    private static StringBuilder header(int width, int height) {
        return new StringBuilder("type octile\nheight ").append(height).append("\nwidth ").append(width).append("\nmap\n");
    }

    private static String format(char[][] g) {
        StringBuilder sb = header(g[0].length, g.length);
        for (char[] row : g) {
            sb.append(row).append('\n');
        }
        return sb.toString();
    }
}
