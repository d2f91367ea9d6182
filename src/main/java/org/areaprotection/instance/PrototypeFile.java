package org.areaprotection.instance;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;

/**
 * The instance files of the paper authors' 2017 prototype (github.com/czmarikaivanova/MALD): a map's
 * grid, then a line {@code Agents:}, a line with the number of agents, then one line per agent,
 * {@code id,row,col,targetRow,targetCol} for an attacker or {@code id,row,col} for a defender, rows and
 * columns 0-based, <em>row first</em> (the prototype indexes its grid {@code [row][col]}). On reading,
 * row becomes y and column x, as everywhere else in this project.
 *
 * <p>The grid part is read either way:
 * <ul>
 * <li>with a MovingAI header ({@code type ...}, {@code height H}, {@code width W}, {@code map}, then H
 *     rows), which is what the prototype's own generator wrote: it copied a {@code .map} file and appended
 *     the block; or</li>
 * <li>without a header: every line before {@code Agents:} is a row (blank lines just before
 *     {@code Agents:} are skipped), all rows of one length.</li>
 * </ul>
 * As in the prototype, only {@code .} is passable: the MovingAI characters {@code G S @ O T W} are all
 * read as obstacles (so a map with {@code G} or {@code S} cells reads differently here than as a
 * {@code .map}); any other character is an error. Agents may come in any order; attackers are numbered in
 * file order, and so are defenders. Ids must be distinct integers and are otherwise not used. The
 * prototype has no number of steps: the caller gives it ({@value InstanceBuilder#DEFAULT_STEPS} by default).
 */
public final class PrototypeFile {
    private PrototypeFile() {
    }

    /** Reads a prototype file with its own grid and {@value InstanceBuilder#DEFAULT_STEPS} steps. */
    public static Instance load(Path file) {
        return load(file, null, InstanceBuilder.DEFAULT_STEPS);
    }

    /**
     * Reads a prototype file.
     *
     * @param map   the map to use instead of the file's grid (its size must be the grid's), or null
     * @param steps the number of steps T
     * @throws InputException naming file, line and column of the first problem
     */
    public static Instance load(Path file, GridMap map, int steps) {
        Objects.requireNonNull(file, "file");
        return parse(file.toString(), fileName(file), Text.lines(file, StandardCharsets.ISO_8859_1), map, steps);
    }

    /** The grid of a prototype file, named after the file, read by the prototype's rule (only {@code .} passable). */
    public static GridMap loadMap(Path file) {
        Objects.requireNonNull(file, "file");
        List<String> lines = Text.lines(file, StandardCharsets.ISO_8859_1);
        String name = file.toString();
        agentsLine(name, lines);
        return GridMap.read(name, fileName(file), lines);
    }

    /**
     * Parses prototype lines.
     *
     * @param name    the file name in messages
     * @param mapName the name of the map read from the grid (plan files record it)
     * @param map     the map to use instead of the grid, or null
     */
    public static Instance parse(String name, String mapName, List<String> lines, GridMap map, int steps) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(mapName, "mapName");
        Objects.requireNonNull(lines, "lines");
        int agentsAt = agentsLine(name, lines);
        GridMap grid = GridMap.read(name, mapName, lines); // the grid before 'Agents:', by the prototype's rule
        if (map != null && (map.width() != grid.width() || map.height() != grid.height())) {
            throw InputException.at(name, 1, 0, "the grid is " + grid.width() + " x " + grid.height() + " (width x height), but map "
                    + map.name() + " is " + map.width() + " x " + map.height());
        }
        InstanceBuilder b = new InstanceBuilder(map != null ? map : grid).steps(steps);
        int countLine = agentsAt + 1;
        if (countLine >= lines.size() || lines.get(countLine).isBlank()) {
            throw InputException.at(name, countLine + 1, 0, "expected the number of agents after 'Agents:'");
        }
        int count = Text.parseInt(name, countLine + 1, new Text.Field(lines.get(countLine), 1), "number of agents");
        if (count < 0) {
            throw InputException.at(name, countLine + 1, 1, "number of agents must not be negative, got " + count);
        }
        Map<Integer, Integer> ids = new HashMap<>();
        for (int k = 0; k < count; k++) {
            int i = countLine + 1 + k;
            if (i >= lines.size() || lines.get(i).isBlank()) {
                throw InputException.at(name, i + 1, 0, "expected agent line " + (k + 1) + " of " + count
                        + " (the count on line " + (countLine + 1) + ")");
            }
            int lineNo = i + 1;
            List<Text.Field> f = Text.splitOn(lines.get(i), ',');
            if (f.size() != 3 && f.size() != 5) {
                throw InputException.at(name, lineNo, 0, f.size() + " fields; expected id,row,col (a defender) or "
                        + "id,row,col,targetRow,targetCol (an attacker)");
            }
            int id = Text.parseInt(name, lineNo, f.get(0), "id");
            Integer before = ids.put(id, lineNo);
            if (before != null) {
                throw InputException.at(name, lineNo, f.get(0).column(), "id " + id + " is used on line " + before + " too");
            }
            int row = Text.parseInt(name, lineNo, f.get(1), "row");
            int col = Text.parseInt(name, lineNo, f.get(2), "col");
            int at = f.get(1).column() + Text.leading(f.get(1).text());
            if (f.size() == 5) {
                int targetRow = Text.parseInt(name, lineNo, f.get(3), "targetRow");
                int targetCol = Text.parseInt(name, lineNo, f.get(4), "targetCol");
                int targetAt = f.get(3).column() + Text.leading(f.get(3).text());
                b.attacker(col, row, targetCol, targetRow, name, lineNo, at, targetAt);
            } else {
                b.defender(col, row, name, lineNo, at);
            }
        }
        for (int i = countLine + 1 + count; i < lines.size(); i++) {
            if (!lines.get(i).isBlank()) {
                throw InputException.at(name, i + 1, 0, "more agent lines than the count " + count + " on line " + (countLine + 1));
            }
        }
        return b.build();
    }

    /**
     * The instance as the prototype reads it: a MovingAI header, the grid ({@code .} passable, {@code @}
     * blocked), the line {@code Agents: }, the number of agents, then the attackers in index order
     * ({@code id,row,col,targetRow,targetCol}, ids from 0) and the defenders ({@code id,row,col}). Reading
     * it back with {@link #parse} gives the same instance (steps aside: the prototype has none). O(cells).
     */
    public static String format(Instance instance) {
        Objects.requireNonNull(instance, "instance");
        GridMap map = instance.map();
        StringBuilder sb = new StringBuilder(map.cells() + map.height() + 32 * instance.agents() + 64);
        sb.append("type octile\nheight ").append(map.height()).append("\nwidth ").append(map.width()).append("\nmap\n");
        for (int y = 0; y < map.height(); y++) {
            for (int x = 0; x < map.width(); x++) {
                sb.append(map.isPassable(x, y) ? '.' : '@');
            }
            sb.append('\n');
        }
        sb.append("Agents: \n").append(instance.agents()).append('\n');
        int id = 0;
        for (int a = 0; a < instance.attackers(); a++) {
            int s = instance.attackerStart(a);
            int t = instance.attackerTarget(a);
            sb.append(id++).append(',').append(map.y(s)).append(',').append(map.x(s)).append(',')
                    .append(map.y(t)).append(',').append(map.x(t)).append('\n');
        }
        for (int d = 0; d < instance.defenders(); d++) {
            int s = instance.defenderStart(d);
            sb.append(id++).append(',').append(map.y(s)).append(',').append(map.x(s)).append('\n');
        }
        return sb.toString();
    }

    /** Writes {@link #format} to {@code file} whole (never half-written). */
    public static void save(Instance instance, Path file) {
        Objects.requireNonNull(file, "file");
        AtomicFile.writeText(file, format(instance));
    }

    /** True for the prototype's form: some line is {@code Agents:}. */
    static boolean isPrototype(List<String> lines) {
        for (String l : lines) {
            if (isAgentsLine(l)) {
                return true;
            }
        }
        return false;
    }

    private static boolean isAgentsLine(String l) {
        String t = l.trim();
        return t.equals("Agents:") || t.equals("Agents");
    }

    private static int agentsLine(String name, List<String> lines) {
        for (int i = 0; i < lines.size(); i++) {
            if (isAgentsLine(lines.get(i))) {
                return i;
            }
        }
        throw InputException.at(name, lines.size() + 1, 0, "no 'Agents:' line after the grid");
    }

    static String fileName(Path file) {
        Path f = file.getFileName();
        return f == null ? file.toString() : f.toString();
    }
}
