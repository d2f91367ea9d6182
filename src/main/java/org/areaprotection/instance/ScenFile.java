package org.areaprotection.instance;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.areaprotection.Echo;
import org.areaprotection.OutputSet;
import org.areaprotection.RecordedName;
import org.areaprotection.InputException;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;

/**
 * A MovingAI scenario ({@code .scen}) file: a {@code version 1} or {@code version 1.0} line, then one
 * line per problem with the columns bucket, map, map width, map height, start x, start y, goal x, goal y
 * and optimal length (x = column, y = row, (0,0) top-left). The MAPF benchmark files separate columns by
 * tabs, the older {@code version 1.0} files by spaces; either separator is read with either version (a
 * line with a tab is split on tabs, so map names may hold spaces there). The optimal-length column is
 * octile and means nothing on this project's 4-connected grid: it is not read (and may be absent).
 * Blank lines are skipped.
 *
 * <p>Scenario lines become agents through an {@link InstanceBuilder}: {@link #addAttackers} takes lines'
 * starts and goals as attackers' starts and targets, {@link #addDefenders} takes lines' starts only.
 * Each used line's map size must be the map's; a problem with a line (a size that is not the map's, a
 * cell off the map or on an obstacle, a clash with another agent) is reported at that line and column.
 */
public final class ScenFile {
    /**
     * One problem line of the file.
     *
     * @param line the 1-based line number in the file
     */
    public record Entry(int line, int bucket, String map, int width, int height, int startX, int startY, int goalX,
            int goalY) {
    }

    private final String name;
    private final Path file;
    private final String version;
    private final List<Entry> entries;
    private final int[][] columns; // per entry: columns of map, width, startX, goalX

    private ScenFile(String name, Path file, String version, List<Entry> entries, int[][] columns) {
        this.name = name;
        this.file = file;
        this.version = version;
        this.entries = List.copyOf(entries);
        this.columns = columns;
    }

    /**
     * Reads a {@code .scen} file.
     *
     * @throws InputException naming file, line and column of the first malformed line
     */
    public static ScenFile read(Path file) {
        Objects.requireNonNull(file, "file");
        return parse(file.toString(), file, Text.lines(file, StandardCharsets.ISO_8859_1));
    }

    /** Parses {@code .scen} lines; {@code name} appears in messages and map names resolve from the working directory. */
    public static ScenFile parse(String name, List<String> lines) {
        return parse(Objects.requireNonNull(name, "name"), null, Objects.requireNonNull(lines, "lines"));
    }

    private static ScenFile parse(String name, Path file, List<String> lines) {
        if (lines.isEmpty() || lines.get(0).isBlank()) {
            throw InputException.at(name, 1, 0, "expected 'version 1' or 'version 1.0' on the first line");
        }
        List<Text.Field> head = Text.splitWhitespace(lines.get(0));
        if (head.size() != 2 || !head.get(0).text().equals("version")) {
            throw InputException.at(name, 1, 1, "expected 'version 1' or 'version 1.0', found '"
                    + Text.abbreviate(lines.get(0).trim()) + "'");
        }
        String version = head.get(1).text();
        if (!version.equals("1") && !version.equals("1.0")) {
            throw InputException.at(name, 1, head.get(1).column(), "unknown scenario version '" + Text.abbreviate(version)
                    + "' (known: 1, 1.0)");
        }
        List<Entry> entries = new ArrayList<>();
        List<int[]> cols = new ArrayList<>();
        for (int i = 1; i < lines.size(); i++) {
            String line = lines.get(i).stripTrailing(); // a trailing separator is no extra column
            if (line.isBlank()) {
                continue;
            }
            int lineNo = i + 1;
            List<Text.Field> f = line.indexOf('\t') >= 0 ? Text.splitOn(line, '\t') : Text.splitWhitespace(line);
            if (f.size() < 8 || f.size() > 9) {
                throw InputException.at(name, lineNo, 0, f.size() + " columns, expected 9: bucket, map, width, height, "
                        + "start x, start y, goal x, goal y, optimal length");
            }
            int bucket = Text.parseInt(name, lineNo, f.get(0), "bucket");
            String map = f.get(1).text().trim();
            if (map.isEmpty()) {
                throw InputException.at(name, lineNo, f.get(1).column(), "empty map name");
            }
            int width = Text.parseInt(name, lineNo, f.get(2), "map width");
            int height = Text.parseInt(name, lineNo, f.get(3), "map height");
            int sx = Text.parseInt(name, lineNo, f.get(4), "start x");
            int sy = Text.parseInt(name, lineNo, f.get(5), "start y");
            int gx = Text.parseInt(name, lineNo, f.get(6), "goal x");
            int gy = Text.parseInt(name, lineNo, f.get(7), "goal y");
            entries.add(new Entry(lineNo, bucket, map, width, height, sx, sy, gx, gy));
            cols.add(new int[] {f.get(1).column(), f.get(2).column(), f.get(4).column(), f.get(6).column()});
        }
        return new ScenFile(name, file, version, entries, cols.toArray(new int[0][]));
    }

    /** The name used in messages (the path as given). */
    public String name() {
        return name;
    }

    /** {@code "1"} or {@code "1.0"}. */
    public String version() {
        return version;
    }

    /** The problem lines in file order. */
    public List<Entry> entries() {
        return entries;
    }

    public int size() {
        return entries.size();
    }

    /**
     * The map file the scenario names, found as: the map column relative to the scenario's folder, then
     * its last path element in that folder (the {@code version 1.0} files name {@code maps/wc3maps/...}
     * paths that do not exist beside them), then the map column relative to the working directory.
     *
     * @throws InputException when the file has no lines or none of these exists
     */
    public Path mapFile() {
        if (entries.isEmpty()) {
            throw InputException.at(name, 0, 0, "no scenario lines, so no map named; give --map");
        }
        Entry e = entries.get(0);
        List<Path> candidates = new ArrayList<>();
        try {
            Path named = Path.of(e.map());
            Path dir = file == null ? null : file.toAbsolutePath().getParent();
            if (named.isAbsolute()) {
                candidates.add(named);
            } else {
                if (dir != null) {
                    candidates.add(dir.resolve(named));
                    if (named.getFileName() != null) {
                        candidates.add(dir.resolve(named.getFileName()));
                    }
                }
                candidates.add(named);
            }
        } catch (InvalidPathException ex) {
            throw InputException.at(name, e.line(), columns[0][0], "map name '" + Text.abbreviate(e.map()) + "' is not a path");
        }
        for (Path p : candidates) {
            if (Files.isRegularFile(p)) {
                return p;
            }
        }
        throw InputException.at(name, e.line(), columns[0][0], "map '" + Text.abbreviate(e.map())
                + "' not found beside the scenario file nor in the working directory; give --map");
    }

    /**
     * Adds the lines {@code from .. from+count-1} (0-based among the problem lines) as attackers: start
     * to start, goal to target. The attackers are numbered after those already in the builder, in line order.
     *
     * @param builder the instance being built; its map must have every used line's width and height
     * @param from    the first problem line to use, 0-based (0 is the line after {@code version})
     * @param count   how many consecutive lines to use, 0 or more
     * @return {@code builder}, for chaining
     * @throws InputException when the file has fewer lines, a used line's map size is not the map's, or a
     *     cell is off the map, blocked or clashes with another agent (naming the line and column)
     * @throws IllegalArgumentException when {@code from} or {@code count} is negative
     */
    public InstanceBuilder addAttackers(InstanceBuilder builder, int from, int count) {
        check(builder, from, count, "attackers");
        for (int i = from; i < from + count; i++) {
            Entry e = entries.get(i);
            builder.attacker(e.startX(), e.startY(), e.goalX(), e.goalY(), name, e.line(), columns[i][2], columns[i][3]);
        }
        return builder;
    }

    /**
     * Adds the starts of the lines {@code from .. from+count-1} (0-based) as defenders; their goals are not
     * read. To take attackers and defenders from one file, give the defenders the lines after the
     * attackers': {@code addAttackers(b, 0, m)} then {@code addDefenders(b, m, n)}.
     *
     * @param builder the instance being built; its map must have every used line's width and height
     * @param from    the first problem line to use, 0-based
     * @param count   how many consecutive lines to use, 0 or more
     * @return {@code builder}, for chaining
     * @throws InputException as for {@link #addAttackers}
     * @throws IllegalArgumentException when {@code from} or {@code count} is negative
     */
    public InstanceBuilder addDefenders(InstanceBuilder builder, int from, int count) {
        check(builder, from, count, "defenders");
        for (int i = from; i < from + count; i++) {
            Entry e = entries.get(i);
            builder.defender(e.startX(), e.startY(), name, e.line(), columns[i][2]);
        }
        return builder;
    }

    /**
     * The attackers of an instance as a MovingAI {@code version 1} scenario, tab-separated: one line per
     * attacker in index order, {@code bucket, mapName, width, height, start x, start y, target x, target y,
     * length}. A {@code .scen} has no place for defenders, so they are left out. The length column is the
     * 4-connected shortest-path length on the static map (MovingAI's own files give the octile length; this
     * project does not read the column), and the bucket is that length divided by 4, as in the MAPF
     * benchmark files. O(attackers x cells) time for the distances.
     *
     * @param mapName the map column, e.g. the map's file name
     * @throws InputException when an attacker's target cannot be reached from its start
     */
    public static String format(Instance instance, String mapName) {
        Objects.requireNonNull(instance, "instance");
        Objects.requireNonNull(mapName, "mapName");
        if (mapName.isEmpty() || mapName.contains("\t") || mapName.contains("\n")) {
            throw new IllegalArgumentException("map name must be non-empty and hold no tab or line end: '" + mapName + "'");
        }
        GridMap map = instance.map();
        int[] dist = new int[map.cells()];
        int[] queue = new int[map.cells()];
        StringBuilder sb = new StringBuilder("version 1\n");
        for (int a = 0; a < instance.attackers(); a++) {
            int start = instance.attackerStart(a);
            int target = instance.attackerTarget(a);
            int length = DistanceFields.bfs(map, target, dist, queue)[start];
            if (length == DistanceFields.UNREACHABLE) {
                throw new InputException("attacker " + a + "'s target " + map.format(target) + " cannot be reached from its start "
                        + map.format(start) + ": a .scen line needs a path");
            }
            sb.append(length / 4).append('\t').append(mapName).append('\t').append(map.width()).append('\t').append(map.height())
                    .append('\t').append(map.x(start)).append('\t').append(map.y(start))
                    .append('\t').append(map.x(target)).append('\t').append(map.y(target)).append('\t').append(length).append('\n');
        }
        return sb.toString();
    }

    /**
     * Writes {@link #format} to {@code file} atomically, naming the map by {@code mapFile}'s file name (the
     * MAPF benchmark convention; {@link #mapFile()} then finds a map kept beside the scenario).
     */
    public static void save(Instance instance, Path mapFile, Path file) {
        OutputSet.commitAll(out -> save(instance, mapFile, file, out));
    }

    /**
     * As {@link #save(Instance, Path, Path)}, staged in {@code outputs} (in place at its commit).
     *
     * @throws InputException when the map's name cannot be a .scen column ({@link RecordedName}, or a tab)
     */
    public static void save(Instance instance, Path mapFile, Path file, OutputSet outputs) {
        Objects.requireNonNull(file, "file");
        Path name = Objects.requireNonNull(mapFile, "mapFile").getFileName();
        String mapName = RecordedName.require(name == null ? instance.map().name() : name.toString(), file);
        if (mapName.contains("\t")) {
            throw new InputException(file + ": cannot record the map's file name " + Echo.quote(mapName)
                    + " in it (a tab in the name); rename the map file");
        }
        outputs.writeText(file, format(instance, mapName));
    }

    /** The instance of the first {@code attackers} lines on {@code map}, without defenders. */
    public Instance instance(GridMap map, int attackers, int steps) {
        return addAttackers(new InstanceBuilder(map).steps(steps), 0, attackers).build();
    }

    private void check(InstanceBuilder builder, int from, int count, String agents) {
        Objects.requireNonNull(builder, "builder");
        if (from < 0 || count < 0) {
            throw new IllegalArgumentException("from and count must not be negative, got " + from + ", " + count);
        }
        if ((long) from + count > entries.size()) {
            int last = entries.isEmpty() ? 1 : entries.get(entries.size() - 1).line();
            throw InputException.at(name, last, 0, count + " " + agents + " need scenario lines " + (from + 1) + ".."
                    + ((long) from + count) + ", but the file has " + entries.size());
        }
        GridMap map = builder.map();
        for (int i = from; i < from + count; i++) {
            Entry e = entries.get(i);
            if (e.width() != map.width() || e.height() != map.height()) {
                throw InputException.at(name, e.line(), columns[i][1], "map size " + e.width() + " x " + e.height()
                        + " (width x height), but map " + map.name() + " is " + map.width() + " x " + map.height());
            }
        }
    }
}
