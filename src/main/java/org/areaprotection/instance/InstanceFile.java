package org.areaprotection.instance;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.areaprotection.OutputSet;
import org.areaprotection.RecordedName;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;

/**
 * This project's instance file: one concrete instance as text, so that a run can be repeated exactly
 * and shared. Written by {@link #format}/{@link #save}, read by {@link #load}/{@link #read}:
 * <pre>
 * area-protection-instance 1
 * # attacker (start) (target), defender (start); x = column, y = row, (0,0) top-left
 * map_file=empty-32-32.map
 * width=32
 * height=32
 * steps=150
 * attackers=2
 * defenders=1
 * attacker (12,24) (21,23)
 * attacker (23,26) (30,20)
 * defender (5,5)
 * </pre>
 * The first line names the format and its version. Lines starting with {@code #} and blank lines are
 * ignored anywhere. The header keys {@code map_file}, {@code width}, {@code height}, {@code steps},
 * {@code attackers}, {@code defenders} come each exactly once, in any order, before the agent lines.
 * Attackers are numbered in the order of their lines, and so are defenders; the counts must match the
 * lines. {@code map_file} is a path relative to the instance file's folder (tried first) or to the
 * working directory; the map's size must be {@code width} x {@code height}. It may also name a
 * 2017-prototype file, whose grid is then used ({@link PrototypeFile}).
 *
 * <p>{@link #load} also accepts a file in the prototype's form ({@code Agents:} block), recognised by
 * its first line not being {@code area-protection-instance}. Saving and loading an instance gives back
 * the same instance (same cells in the same order), hence the same run for the same strategy and seed.
 */
public final class InstanceFile {
    /** The first word of every instance file. */
    public static final String FORMAT = "area-protection-instance";
    /** The version this code writes and reads. */
    public static final int VERSION = 1;

    private static final List<String> KEYS = List.of("map_file", "width", "height", "steps", "attackers", "defenders");

    /**
     * An instance as read, with the map file it was played on.
     *
     * @param mapFile the file the map was read from; null when the caller supplied the map
     */
    public record Loaded(Instance instance, Path mapFile) {
    }

    private InstanceFile() {
    }

    /** The instance as text, recording {@code mapFile} as the map's file name. */
    public static String format(Instance instance, String mapFile) {
        Objects.requireNonNull(instance, "instance");
        Objects.requireNonNull(mapFile, "mapFile");
        if (mapFile.isEmpty() || mapFile.indexOf('\n') >= 0 || mapFile.indexOf('\r') >= 0) {
            throw new IllegalArgumentException("map file name must be one non-empty line, got '" + mapFile + "'");
        }
        GridMap map = instance.map();
        StringBuilder sb = new StringBuilder(160 + instance.agents() * 28);
        sb.append(FORMAT).append(' ').append(VERSION).append('\n');
        sb.append("# attacker (start) (target), defender (start); x = column, y = row, (0,0) top-left\n");
        sb.append("map_file=").append(mapFile).append('\n');
        sb.append("width=").append(map.width()).append('\n');
        sb.append("height=").append(map.height()).append('\n');
        sb.append("steps=").append(instance.steps()).append('\n');
        sb.append("attackers=").append(instance.attackers()).append('\n');
        sb.append("defenders=").append(instance.defenders()).append('\n');
        for (int a = 0; a < instance.attackers(); a++) {
            sb.append("attacker ").append(map.format(instance.attackerStart(a))).append(' ')
                    .append(map.format(instance.attackerTarget(a))).append('\n');
        }
        for (int d = 0; d < instance.defenders(); d++) {
            sb.append("defender ").append(map.format(instance.defenderStart(d))).append('\n');
        }
        return sb.toString();
    }

    /**
     * Writes the instance to {@code file} (atomically), recording the map as {@code mapFile}'s path
     * relative to {@code file}'s folder, so the pair can be moved together.
     *
     * @throws InputException when that path cannot be recorded ({@link RecordedName}) or the file not written
     */
    public static void save(Instance instance, Path mapFile, Path file) {
        OutputSet.commitAll(out -> save(instance, mapFile, file, out));
    }

    /** As {@link #save(Instance, Path, Path)}, staged in {@code outputs} (in place at its commit). */
    public static void save(Instance instance, Path mapFile, Path file, OutputSet outputs) {
        Objects.requireNonNull(mapFile, "mapFile");
        Objects.requireNonNull(file, "file");
        // the name is formed once the folder is known to be one, so "x.map/y.inst" is named as such
        outputs.write(file, out -> out.write(format(instance, RecordedName.require(relative(file, mapFile), file))
                .getBytes(java.nio.charset.StandardCharsets.UTF_8)));
    }

    /** Writes the instance to {@code file}, recording the map by its name (a map file beside the instance file). */
    public static void save(Instance instance, Path file) {
        OutputSet.commitAll(out -> save(instance, file, out));
    }

    /** As {@link #save(Instance, Path)}, staged in {@code outputs}. */
    public static void save(Instance instance, Path file, OutputSet outputs) {
        Objects.requireNonNull(instance, "instance");
        Objects.requireNonNull(file, "file");
        outputs.writeText(file, format(instance, RecordedName.require(instance.map().name(), file)));
    }

    /**
     * {@code map} relative to the folder of {@code file}, with {@code /} separators, when the two share a
     * folder below the root (so the pair can move together); otherwise the absolute path.
     */
    static String relative(Path file, Path map) {
        Path abs = map.toAbsolutePath().normalize();
        Path dir = file.toAbsolutePath().normalize().getParent();
        String s = abs.toString();
        if (dir != null) {
            try {
                Path rel = dir.relativize(abs);
                int up = 0;
                while (up < rel.getNameCount() && rel.getName(up).toString().equals("..")) {
                    up++;
                }
                if (up < dir.getNameCount()) { // a common folder below the root
                    s = rel.toString();
                }
            } catch (IllegalArgumentException e) {
                // another root (drive): keep the absolute path
            }
        }
        return s.replace(abs.getFileSystem().getSeparator(), "/");
    }

    /** Reads an instance file (or a prototype file), finding its map as the format says. */
    public static Instance load(Path file) {
        return read(file, null).instance();
    }

    /**
     * Reads an instance file or a file in the 2017 prototype's form.
     *
     * @param map the map to play on instead of the one the file names (or, for a prototype file, holds);
     *            its size must be the file's. Null: the file's own.
     * @throws InputException naming file, line and column of the first problem
     */
    public static Loaded read(Path file, GridMap map) {
        Objects.requireNonNull(file, "file");
        String name = file.toString();
        List<String> lines = Text.lines(file, StandardCharsets.UTF_8);
        if (!isInstanceFile(lines) && PrototypeFile.isPrototype(lines)) {
            Instance inst = PrototypeFile.parse(name, PrototypeFile.fileName(file), lines, map, InstanceBuilder.DEFAULT_STEPS);
            return new Loaded(inst, map == null ? file : null);
        }
        Path dir = file.toAbsolutePath().getParent();
        Path[] mapFile = new Path[1];
        Instance inst = parse(name, lines, (ref, line, col) -> {
            if (map != null) {
                return map;
            }
            Path p = resolve(name, dir, ref, line, col);
            mapFile[0] = p;
            return GridMap.load(p); // a MovingAI .map, or the grid of a prototype file
        });
        return new Loaded(inst, mapFile[0]);
    }

    /**
     * Parses instance-file lines on a given map (the file's {@code map_file} is not opened).
     *
     * @throws InputException naming {@code name}, line and column of the first problem
     */
    public static Instance parse(String name, List<String> lines, GridMap map) {
        Objects.requireNonNull(map, "map");
        return parse(Objects.requireNonNull(name, "name"), Objects.requireNonNull(lines, "lines"), (ref, line, col) -> map);
    }

    private static Path resolve(String name, Path dir, String ref, int line, int col) {
        List<Path> candidates = new ArrayList<>();
        try {
            Path p = Path.of(ref);
            if (p.isAbsolute()) {
                candidates.add(p);
            } else {
                if (dir != null) {
                    candidates.add(dir.resolve(p));
                }
                candidates.add(p);
            }
        } catch (InvalidPathException e) {
            throw InputException.at(name, line, col, "map_file '" + Text.abbreviate(ref) + "' is not a path");
        }
        for (Path c : candidates) {
            if (Files.isRegularFile(c)) {
                return c;
            }
        }
        throw InputException.at(name, line, col, "map file '" + Text.abbreviate(ref)
                + "' not found beside the instance file nor in the working directory (give --map to name it)");
    }

    private static boolean isInstanceFile(List<String> lines) {
        for (String l : lines) {
            String t = l.trim();
            if (t.isEmpty() || t.startsWith("#")) {
                continue;
            }
            return t.equals(FORMAT) || t.startsWith(FORMAT + " ");
        }
        return false;
    }

    /** Where the map comes from: given the map_file value and its place in the file. */
    private interface MapSource {
        GridMap get(String ref, int line, int column);
    }

    private static Instance parse(String name, List<String> lines, MapSource maps) {
        int i = skip(lines, 0);
        if (i >= lines.size()) {
            throw InputException.at(name, 1, 0, "empty file; expected '" + FORMAT + " " + VERSION + "'");
        }
        List<Text.Field> head = Text.splitWhitespace(lines.get(i));
        if (head.isEmpty() || !head.get(0).text().equals(FORMAT)) {
            throw InputException.at(name, i + 1, 1, "expected '" + FORMAT + " " + VERSION + "' (or a 2017-prototype file"
                    + " with an 'Agents:' block), found '" + Text.abbreviate(lines.get(i).trim()) + "'");
        }
        if (head.size() != 2 || !head.get(1).text().equals(Integer.toString(VERSION))) {
            throw InputException.at(name, i + 1, head.get(0).text().length() + 2, "unsupported version '"
                    + (head.size() > 1 ? Text.abbreviate(head.get(1).text()) : "") + "' (this program reads version " + VERSION + ")");
        }
        // header: key=value lines until the first agent line
        Map<String, String> values = new LinkedHashMap<>();
        Map<String, Integer> keyLine = new LinkedHashMap<>();
        i = skip(lines, i + 1);
        while (i < lines.size() && !isAgentLine(lines.get(i))) {
            String l = lines.get(i);
            int eq = l.indexOf('=');
            String key = eq < 0 ? l.trim() : l.substring(0, eq).trim();
            if (eq < 0 || !KEYS.contains(key)) {
                throw InputException.at(name, i + 1, 1, (eq < 0 ? "expected key=value or an agent line, found '"
                        : "unknown key '") + Text.abbreviate(eq < 0 ? l.trim() : key) + "' (keys: " + String.join(", ", KEYS)
                        + "; agent lines: attacker (x,y) (x,y), defender (x,y))");
            }
            if (values.containsKey(key)) {
                throw InputException.at(name, i + 1, 1, key + " given twice (first on line " + keyLine.get(key) + ")");
            }
            values.put(key, l.substring(eq + 1).trim());
            keyLine.put(key, i + 1);
            i = skip(lines, i + 1);
        }
        for (String k : KEYS) {
            if (!values.containsKey(k)) {
                throw InputException.at(name, (i < lines.size() ? i : endOfText(lines)) + 1, 0, "missing '" + k
                        + "=' before the agent lines");
            }
        }
        int width = headerInt(name, values, keyLine, "width", 1);
        int height = headerInt(name, values, keyLine, "height", 1);
        int steps = headerInt(name, values, keyLine, "steps", 0);
        int attackers = headerInt(name, values, keyLine, "attackers", 0);
        int defenders = headerInt(name, values, keyLine, "defenders", 0);
        int mapLine = keyLine.get("map_file");
        if (values.get("map_file").isEmpty()) {
            throw InputException.at(name, mapLine, 10, "map_file is empty");
        }
        GridMap map = maps.get(values.get("map_file"), mapLine, valueColumn(lines.get(mapLine - 1)));
        if (map.width() != width || map.height() != height) {
            throw InputException.at(name, keyLine.get("width"), 0, "width=" + width + ", height=" + height + ", but map "
                    + map.name() + " is " + map.width() + " x " + map.height());
        }

        InstanceBuilder b = new InstanceBuilder(map).steps(steps);
        for (; i < lines.size(); i = skip(lines, i + 1)) {
            String l = lines.get(i);
            int lineNo = i + 1;
            if (!isAgentLine(l)) {
                throw InputException.at(name, lineNo, 1, "expected an agent line 'attacker (x,y) (x,y)' or 'defender (x,y)', found '"
                        + Text.abbreviate(l.trim()) + "' (the header keys come first)");
            }
            int p = Text.leading(l);
            boolean attacker = l.startsWith("attacker", p);
            p += attacker ? "attacker".length() : "defender".length();
            int[] start = pair(name, lineNo, l, p);
            if (attacker) {
                int[] target = pair(name, lineNo, l, start[3]);
                end(name, lineNo, l, target[3]);
                if (b.attackers() == attackers) {
                    throw InputException.at(name, lineNo, 0, "more attacker lines than attackers=" + attackers
                            + " (line " + keyLine.get("attackers") + ")");
                }
                b.attacker(start[0], start[1], target[0], target[1], name, lineNo, start[2], target[2]);
            } else {
                end(name, lineNo, l, start[3]);
                if (b.defenders() == defenders) {
                    throw InputException.at(name, lineNo, 0, "more defender lines than defenders=" + defenders
                            + " (line " + keyLine.get("defenders") + ")");
                }
                b.defender(start[0], start[1], name, lineNo, start[2]);
            }
        }
        if (b.attackers() < attackers || b.defenders() < defenders) {
            boolean a = b.attackers() < attackers;
            int end = endOfText(lines);
            int have = a ? b.attackers() : b.defenders();
            throw InputException.at(name, end + 1, 0, "the file ends after " + have + (a ? " attacker" : " defender")
                    + (have == 1 ? " line" : " lines") + ", but " + (a ? "attackers=" + attackers : "defenders=" + defenders)
                    + " (line " + keyLine.get(a ? "attackers" : "defenders") + ")");
        }
        return b.build();
    }

    /** The number of lines up to the last non-blank one. */
    private static int endOfText(List<String> lines) {
        int end = lines.size();
        while (end > 0 && lines.get(end - 1).isBlank()) {
            end--;
        }
        return end;
    }

    private static int skip(List<String> lines, int i) {
        while (i < lines.size()) {
            String t = lines.get(i).trim();
            if (!t.isEmpty() && !t.startsWith("#")) {
                break;
            }
            i++;
        }
        return i;
    }

    private static boolean isAgentLine(String l) {
        String t = l.trim();
        return word(t, "attacker") || word(t, "defender");
    }

    private static boolean word(String t, String w) {
        return t.startsWith(w) && (t.length() == w.length() || t.charAt(w.length()) == ' ' || t.charAt(w.length()) == '\t'
                || t.charAt(w.length()) == '(');
    }

    private static int valueColumn(String line) {
        int eq = line.indexOf('=');
        return eq + 2 + Text.leading(line.substring(eq + 1));
    }

    private static int headerInt(String name, Map<String, String> values, Map<String, Integer> keyLine, String key, int min) {
        String v = values.get(key);
        int line = keyLine.get(key);
        int n;
        try {
            n = Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw InputException.at(name, line, 0, key + " '" + Text.abbreviate(v) + "' is not an integer");
        }
        if (n < min) {
            throw InputException.at(name, line, 0, key + " must be at least " + min + ", got " + n);
        }
        return n;
    }

    /**
     * Reads {@code (x,y)} after optional blanks from index {@code p}; returns x, y, the 1-based column of
     * the opening parenthesis and the index after the closing one.
     */
    private static int[] pair(String name, int lineNo, String l, int p) {
        int i = p;
        while (i < l.length() && (l.charAt(i) == ' ' || l.charAt(i) == '\t')) {
            i++;
        }
        if (i >= l.length() || l.charAt(i) != '(') {
            throw InputException.at(name, lineNo, i + 1, "expected a cell (x,y)");
        }
        int close = l.indexOf(')', i);
        if (close < 0) {
            throw InputException.at(name, lineNo, i + 1, "unclosed cell: expected (x,y)");
        }
        String inner = l.substring(i + 1, close);
        int comma = inner.indexOf(',');
        try {
            if (comma < 0) {
                throw new NumberFormatException();
            }
            int x = Integer.parseInt(inner.substring(0, comma).trim());
            int y = Integer.parseInt(inner.substring(comma + 1).trim());
            return new int[] {x, y, i + 1, close + 1};
        } catch (NumberFormatException e) {
            throw InputException.at(name, lineNo, i + 1, "bad cell '" + Text.abbreviate(l.substring(i, close + 1))
                    + "': expected (x,y), two integers");
        }
    }

    private static void end(String name, int lineNo, String l, int p) {
        for (int i = p; i < l.length(); i++) {
            char c = l.charAt(i);
            if (c != ' ' && c != '\t') {
                throw InputException.at(name, lineNo, i + 1, "unexpected '" + Text.abbreviate(l.substring(i).trim())
                        + "' after the agent's cells");
            }
        }
    }
}
