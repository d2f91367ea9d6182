package org.areaprotection.instance;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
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
                .getBytes(StandardCharsets.UTF_8)));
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
        Instance inst = InstanceParser.parse(name, lines, (ref, line, col) -> {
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
        return InstanceParser.parse(Objects.requireNonNull(name, "name"), Objects.requireNonNull(lines, "lines"), (ref, line, col) -> map);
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
}
