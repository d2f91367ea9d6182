package org.areaprotection.sim;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.Echo;
import org.areaprotection.OutputSet;
import org.areaprotection.RecordedName;
import org.areaprotection.InputException;
import org.areaprotection.TextFiles;
import org.areaprotection.grid.GridMap;

/**
 * Plan files (docs/model.md §7): a run's whole course as text in the mapf-visualizer style. Header lines
 * {@code map_file}, {@code agents}, {@code attackers}, {@code defenders}, {@code steps}, {@code starts},
 * {@code goals}, then {@code solution=} and one line per frame {@code k:(x,y),(x,y),...,}.
 *
 * <p>{@link #write} goes through a temporary file and a rename, so a crash never leaves half a plan.
 * {@link #read} is strict: every header key in order, every frame present and numbered in order, each
 * with one pair per agent on the map; the first problem is an {@link InputException} naming the line.
 */
public final class PlanFile {
    /** A plan as read back. {@code trajectory} holds frames 0..2T. */
    public record Plan(String mapFile, int attackers, int defenders, int steps, int[] starts, int[] goals,
            Trajectory trajectory) {
    }

    private PlanFile() {
    }

    /** The plan text of a recorded run. */
    public static String format(RunResult result) {
        Trajectory tr = result.trajectory();
        if (tr == null) {
            throw new IllegalArgumentException("the run was not recorded; use Simulation.recording(true)");
        }
        Instance inst = result.instance();
        GridMap map = inst.map();
        int m = inst.attackers();
        int[] goals = new int[inst.agents()];
        int[] targets = result.attackerTargets(); // the instance's, unless the attackers re-planned
        for (int a = 0; a < m; a++) {
            goals[a] = targets[a];
        }
        for (int d = 0; d < inst.defenders(); d++) {
            goals[m + d] = result.allocation().goal(d);
        }
        StringBuilder sb = new StringBuilder(64 + tr.frames() * tr.agents() * 10);
        sb.append("map_file=").append(map.name()).append('\n');
        sb.append("agents=").append(inst.agents()).append('\n');
        sb.append("attackers=").append(m).append('\n');
        sb.append("defenders=").append(inst.defenders()).append('\n');
        sb.append("steps=").append(inst.steps()).append('\n');
        sb.append("starts=");
        pairs(sb, map, inst.starts(), false);
        sb.append("goals=");
        pairs(sb, map, goals, false);
        sb.append("solution=\n");
        for (int f = 0; f < tr.frames(); f++) {
            sb.append(f).append(':');
            for (int a = 0; a < tr.agents(); a++) {
                int c = tr.cell(f, a);
                sb.append('(').append(map.x(c)).append(',').append(map.y(c)).append("),");
            }
            sb.append('\n');
        }
        return sb.toString();
    }

    private static void pairs(StringBuilder sb, GridMap map, int[] cells, boolean trailingComma) {
        for (int i = 0; i < cells.length; i++) {
            if (i > 0) {
                sb.append(',');
            }
            sb.append('(').append(map.x(cells[i])).append(',').append(map.y(cells[i])).append(')');
        }
        if (trailingComma) {
            sb.append(',');
        }
        sb.append('\n');
    }

    /** Writes the plan of a recorded run to {@code file} atomically (temporary file, then rename). */
    public static void write(RunResult result, Path file) {
        OutputSet.commitAll(out -> write(result, file, out));
    }

    /**
     * Stages the plan of a recorded run in {@code outputs} (in place at its commit).
     *
     * @throws InputException when the map's name cannot be recorded ({@link RecordedName})
     */
    public static void write(RunResult result, Path file, OutputSet outputs) {
        RecordedName.require(result.instance().map().name(), file);
        outputs.writeText(file, format(result));
    }

    /**
     * The name of a plan's companion groups file: {@code FILE.groups}. A plan file has no place for the cell
     * groups a strategy held together (bottlenecks, cuts), so {@code run --plan-out} writes them beside
     * the plan, one line {@code group=(x,y),(x,y),...} per group, and {@code replay} reads them back to
     * draw the same picture.
     */
    public static Path groupsFile(Path plan) {
        return plan.resolveSibling(plan.getFileName() + ".groups");
    }

    /** Writes the run's groups beside the plan, or removes a stale groups file when there are none. */
    public static void writeGroups(RunResult result, Path plan) {
        OutputSet.commitAll(out -> writeGroups(result, plan, out));
    }

    /** As {@link #writeGroups(RunResult, Path)}, staged in {@code outputs}: the write or the removal happens at its commit. */
    public static void writeGroups(RunResult result, Path plan, OutputSet outputs) {
        Path file = groupsFile(plan);
        GridMap map = result.instance().map();
        if (result.allocation().groups().isEmpty()) {
            outputs.remove(file);
            return;
        }
        StringBuilder sb = new StringBuilder();
        for (int[] g : result.allocation().groups()) {
            sb.append("group=");
            pairs(sb, map, g, false);
        }
        outputs.writeText(file, sb.toString());
    }

    /**
     * Reads the groups file beside a plan; no file means no groups.
     *
     * @throws InputException naming the file and line of a malformed line
     */
    public static List<int[]> readGroups(Path plan, GridMap map) {
        Path file = groupsFile(plan);
        if (!Files.exists(file)) {
            return List.of();
        }
        List<String> lines = TextFiles.read(file, StandardCharsets.UTF_8).lines().toList();
        List<int[]> groups = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            if (line.isEmpty()) {
                continue;
            }
            if (!line.startsWith("group=")) {
                throw InputException.at(file.toString(), i + 1, 1, "expected 'group=(x,y),...'");
            }
            String body = line.substring("group=".length());
            int count = body.length() - body.replace("(", "").length();
            if (count == 0) {
                throw InputException.at(file.toString(), i + 1, 7, "a group needs at least one cell");
            }
            groups.add(cells(file.toString(), i + 1, body, "group=".length(), count, map, false));
        }
        return groups;
    }

    /**
     * The {@code map_file} value of a plan (its first line) without reading the rest; {@code run --plan-out}
     * writes the map's file name there.
     *
     * @throws InputException if the file cannot be read or does not start with {@code map_file=}
     */
    public static String mapFileOf(Path file) {
        String first;
        try (java.io.BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            first = in.readLine();
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (IOException | UncheckedIOException e) {
            throw new InputException(file + ": cannot read (" + e.getMessage() + ")");
        }
        List<String> lines = first == null ? List.of() : List.of(first.endsWith("\r") ? first.substring(0, first.length() - 1) : first);
        return value(file.toString(), lines, 0, "map_file");
    }

    /**
     * Reads a plan file for the given map.
     *
     * @throws InputException naming the file and line of the first problem
     */
    public static Plan read(Path file, GridMap map) {
        // String.lines splits as Files.readAllLines did: at LF, CR and CRLF
        return parse(file.toString(), TextFiles.read(file, StandardCharsets.UTF_8).lines().toList(), map);
    }

    /** Parses plan lines; {@code name} appears in messages. */
    public static Plan parse(String name, List<String> rawLines, GridMap map) {
        List<String> lines = new ArrayList<>(rawLines.size());
        for (String l : rawLines) {
            lines.add(l.endsWith("\r") ? l.substring(0, l.length() - 1) : l);
        }
        while (!lines.isEmpty() && lines.get(lines.size() - 1).isBlank()) {
            lines.remove(lines.size() - 1);
        }
        String mapFile = value(name, lines, 0, "map_file");
        int agents = intValue(name, lines, 1, "agents");
        int attackers = intValue(name, lines, 2, "attackers");
        int defenders = intValue(name, lines, 3, "defenders");
        int steps = intValue(name, lines, 4, "steps");
        if ((long) attackers + defenders != agents) {
            throw InputException.at(name, 2, 0, "agents=" + agents + " but attackers + defenders = " + ((long) attackers + defenders));
        }
        int[] starts = cells(name, 6, value(name, lines, 5, "starts"), "starts=".length(), agents, map, false);
        int[] goals = cells(name, 7, value(name, lines, 6, "goals"), "goals=".length(), agents, map, false);
        if (lines.size() < 8 || !lines.get(7).trim().equals("solution=")) {
            throw InputException.at(name, 8, 0, "expected 'solution='");
        }
        long frames = 2L * steps + 1;
        int present = lines.size() - 8;
        // The claimed sizes are checked against the lines present before the frames are allocated, so a
        // small file claiming steps=1000000000 costs no memory; numbering still comes first, so that a
        // missing or repeated line is named where it happens, not at the end.
        Trajectory tr = present == frames ? new Trajectory(attackers, agents, (int) frames) : null;
        for (int f = 0; f < Math.min(frames, present); f++) {
            int lineNo = 9 + f;
            String line = lines.get(8 + f);
            int colon = line.indexOf(':');
            if (colon < 0) {
                throw InputException.at(name, lineNo, 1, "expected '" + f + ":' and the agents' cells");
            }
            String index = line.substring(0, colon).trim();
            if (!index.equals(Integer.toString(f))) {
                throw InputException.at(name, lineNo, 1, "configuration numbered " + Echo.quote(index) + ", expected " + f + " (lines must be in order)");
            }
            int[] cells = cells(name, lineNo, line.substring(colon + 1), colon + 1, agents, map, true);
            if (tr != null) {
                tr.add(cells);
            }
        }
        if (present < frames) {
            throw InputException.at(name, lines.size() + 1, 0, "plan ends after " + present
                    + " configuration lines, steps=" + steps + " needs " + frames);
        }
        if (present > frames) {
            throw InputException.at(name, (int) (8 + frames + 1), 0, "more configuration lines than steps=" + steps + " allows (" + frames + ")");
        }
        return new Plan(mapFile, attackers, defenders, steps, starts, goals, tr);
    }

    private static String value(String name, List<String> lines, int index, String key) {
        if (index >= lines.size()) {
            throw InputException.at(name, index + 1, 0, "missing '" + key + "=' line");
        }
        String line = lines.get(index);
        if (!line.startsWith(key + "=")) {
            throw InputException.at(name, index + 1, 1, "expected '" + key + "=...', found " + Echo.quote(line));
        }
        return line.substring(key.length() + 1).trim();
    }

    private static int intValue(String name, List<String> lines, int index, String key) {
        String v = value(name, lines, index, key);
        try {
            int n = Integer.parseInt(v);
            if (n < 0) {
                throw InputException.at(name, index + 1, key.length() + 2, key + " must not be negative");
            }
            return n;
        } catch (NumberFormatException e) {
            throw InputException.at(name, index + 1, key.length() + 2, key + " " + Echo.quote(v) + " is not a number");
        }
    }

    /**
     * Parses {@code (x,y),(x,y),...} with an optional trailing comma; exactly {@code count} pairs.
     * {@code column0} is where {@code text} starts in its line, so that messages name the line's column.
     */
    private static int[] cells(String name, int lineNo, String text, int column0, int count, GridMap map, boolean trailingComma) {
        // a pair takes at least "(x,y)" and a separator: a short line cannot hold a huge claimed count
        int[] out = new int[Math.min(count, text.length() / 6 + 1)];
        int n = 0;
        int i = 0;
        int len = text.length();
        while (i < len) {
            char c = text.charAt(i);
            if (c == ' ' || c == ',') {
                i++;
                continue;
            }
            if (c != '(') {
                throw InputException.at(name, lineNo, column0 + i + 1, "expected '(' of a pair (x,y), found " + Echo.quote(String.valueOf(c)));
            }
            int close = text.indexOf(')', i);
            if (close < 0) {
                throw InputException.at(name, lineNo, column0 + i + 1, "unclosed pair");
            }
            String[] xy = text.substring(i + 1, close).split(",", -1);
            if (xy.length != 2) {
                throw InputException.at(name, lineNo, column0 + i + 1, "bad pair " + Echo.quote(text.substring(i, close + 1)) + ": expected (x,y)");
            }
            int x;
            int y;
            try {
                x = Integer.parseInt(xy[0].trim());
                y = Integer.parseInt(xy[1].trim());
            } catch (NumberFormatException e) {
                throw InputException.at(name, lineNo, column0 + i + 1, "bad pair " + Echo.quote(text.substring(i, close + 1)) + ": not two integers");
            }
            if (!map.inside(x, y)) {
                throw InputException.at(name, lineNo, column0 + i + 1, "pair (" + x + "," + y + ") is off the " + map.width() + " x " + map.height() + " map");
            }
            if (n == count) {
                throw InputException.at(name, lineNo, column0 + i + 1, "more than " + count + " pairs (agents=" + count + ")");
            }
            if (n == out.length) {
                out = java.util.Arrays.copyOf(out, Math.min(count, 2 * n + 1));
            }
            out[n++] = map.cell(x, y);
            i = close + 1;
        }
        if (n != count) {
            throw InputException.at(name, lineNo, 0, n + " pairs, expected " + count + " (agents=" + count + ")");
        }
        return out;
    }
}
