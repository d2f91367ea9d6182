package org.areaprotection.scenario;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;
import org.areaprotection.InputException;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Semantics;
import org.areaprotection.strategy.Strategies;

/**
 * Reads the scenario line format: {@code key = value} lines, {@code #} comments, blank lines. Every
 * problem is an {@link InputException} of one line naming the source, the line and, where it helps, the
 * column. Checks done here, so that a parsed scenario cannot fail later: keys known and not repeated,
 * numbers and rectangles well formed, every listed map has a file and every placement all three
 * rectangles, rectangles (also moved by a sweep) on the map, {@code overlap} placements with equal and
 * {@code separated} ones with disjoint team rectangles, ratios that give whole numbers of defenders, and
 * rectangles that hold their agents for every seed.
 */
final class ScenarioParser {
    static final String[] ROLES = {"attackers", "defenders", "targets"};
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9_-]+");
    private static final Pattern STRATEGY = Pattern.compile("[A-Za-z0-9_.-]+");
    private static final Set<String> TOP = Set.of("name", "description", "attackers", "steps", "seeds", "ratios",
            "strategies", "attacker-strategies", "placements", "maps", "semantics");
    private static final String KEYS = "name, description, attackers, steps, seeds, ratios, strategies, attacker-strategies, "
            + "placements, maps, semantics, "
            + "map.NAME.file, map.NAME.PLACEMENT.attackers|defenders|targets, "
            + "sweep.PLACEMENT.distances|attackers|defenders|targets, param.KEY";
    /** Upper bound on the seeds or distances one line may expand to. */
    private static final int MAX_LIST = 1_000_000;
    /** Most defenders a ratio may give: a count that fits an int (the map check comes later, per cell). */
    private static final long MAX_AGENTS = Integer.MAX_VALUE;

    /** One {@code key = value} line. */
    private record Line(int number, String key, String value, int valueColumn) {
    }

    /** A word of a value with its column. */
    private record Token(String text, int column) {
    }

    private final String source;
    private final List<String> rawLines;
    private final Scenario.MapSource mapSource;
    private final Map<String, Line> lines = new LinkedHashMap<>();

    ScenarioParser(String source, String text, Scenario.MapSource mapSource) {
        this.source = source;
        this.rawLines = text.lines().toList();
        this.mapSource = mapSource;
    }

    Scenario parse() {
        readLines();
        List<String> mapNames = names(require("maps"), "map");
        List<String> placements = names(require("placements"), "placement");
        checkKeys(new HashSet<>(mapNames), new HashSet<>(placements));

        int attackers = positiveInt(require("attackers"));
        int steps = positiveInt(require("steps"));
        long[] seeds = longList(require("seeds"), Long.MIN_VALUE);
        List<Ratio> ratios = ratios(require("ratios"), attackers);
        Line strategyLine = require("strategies");
        List<String> strategies = new ArrayList<>();
        for (Token t : tokens(strategyLine)) {
            if (!STRATEGY.matcher(t.text()).matches()) {
                throw at(strategyLine, t.column(), "'" + t.text() + "' is not a strategy name");
            }
            if (strategies.contains(t.text())) {
                throw at(strategyLine, t.column(), "strategy '" + t.text() + "' listed twice");
            }
            strategies.add(t.text());
        }
        List<String> attackerStrategies = attackerStrategies();
        Params params = params();
        int maxDefenders = 0;
        for (Ratio r : ratios) {
            maxDefenders = Math.max(maxDefenders, r.defendersFor(attackers));
        }

        Map<String, int[]> distances = new HashMap<>();
        Map<String, int[][]> vectors = new HashMap<>();
        for (String p : placements) {
            sweep(p, distances, vectors);
        }

        Map<String, GridMap> maps = new HashMap<>();
        Map<String, String> mapFiles = new HashMap<>();
        List<Cell> cells = new ArrayList<>();
        for (String m : mapNames) {
            Line fileLine = lines.get("map." + m + ".file");
            if (fileLine == null) {
                throw at(require("maps"), 0, "map '" + m + "' has no line map." + m + ".file = PATH");
            }
            GridMap map = mapSource.load(fileLine.value(), where(fileLine));
            maps.put(m, map);
            mapFiles.put(m, fileLine.value());
            for (String p : placements) {
                Line[] rectLines = new Line[3];
                Rect[] rects = new Rect[3];
                for (int r = 0; r < 3; r++) {
                    String key = "map." + m + "." + p + "." + ROLES[r];
                    rectLines[r] = lines.get(key);
                    if (rectLines[r] == null) {
                        throw at(fileLine, 0, "missing rectangle " + key + " = x0,y0,x1,y1 (map '" + m + "', placement '" + p + "')");
                    }
                    rects[r] = rect(rectLines[r], map);
                }
                checkPlacementKind(p, rects, rectLines);
                int[] ds = distances.get(p);
                for (int d : ds == null ? new int[] {-1} : ds) {
                    Rect[] moved = rects.clone();
                    if (d >= 0) {
                        for (int r = 0; r < 3; r++) {
                            moved[r] = move(rects[r], vectors.get(p)[r], d, map, m, p, r);
                        }
                    }
                    Placement placement = new Placement(moved[0], moved[1], moved[2]);
                    capacity(map, placement, attackers, maxDefenders, rectLines, m, d < 0 ? p : p + "@" + d);
                    for (Ratio ratio : ratios) {
                        cells.add(new Cell(m, map, p, d, ratio, attackers, ratio.defendersFor(attackers), steps, placement,
                                where(rectLines[0])));
                    }
                }
            }
        }
        Line nameLine = lines.get("name");
        String name = nameLine != null ? nameLine.value() : defaultName();
        Line descLine = lines.get("description");
        Line semanticsLine = lines.get("semantics");
        Semantics semantics = Semantics.STANDARD;
        if (semanticsLine != null) {
            try {
                semantics = Semantics.parse(semanticsLine.value(), "semantics");
            } catch (InputException e) {
                throw at(semanticsLine, semanticsLine.valueColumn(), e.getMessage());
            }
        }
        return new Scenario(source, name, descLine == null ? "" : descLine.value(), attackers, steps, seeds, ratios,
                strategies, where(strategyLine), attackerStrategies, params, mapNames, maps, mapFiles, placements, cells,
                settingsText()).withSemantics(semantics);
    }

    /** The optional {@code attacker-strategies} line: registered names, each once; empty when absent. */
    private List<String> attackerStrategies() {
        Line line = lines.get("attacker-strategies");
        List<String> out = new ArrayList<>();
        if (line == null) {
            return out;
        }
        for (Token t : tokens(line)) {
            if (!AttackerStrategies.known(t.text())) {
                throw at(line, t.column(), AttackerStrategies.unknown(t.text()));
            }
            if (out.contains(t.text())) {
                throw at(line, t.column(), "attacker strategy '" + t.text() + "' listed twice");
            }
            out.add(t.text());
        }
        return out;
    }

    /** The scenario's key = value lines, sorted, one per line: what it defines, comments and order aside. */
    private String settingsText() {
        StringBuilder sb = new StringBuilder();
        new TreeSet<>(lines.keySet()).forEach(k -> sb.append(k).append('=').append(lines.get(k).value()).append('\n'));
        return sb.toString();
    }

    private void readLines() {
        for (int i = 0; i < rawLines.size(); i++) {
            String raw = rawLines.get(i);
            String trimmed = raw.strip();
            if (trimmed.isEmpty() || trimmed.startsWith("#")) {
                continue;
            }
            int n = i + 1;
            int eq = raw.indexOf('=');
            if (eq < 0) {
                throw InputException.at(source, n, 1, "expected 'key = value', found '" + trimmed + "'");
            }
            String key = raw.substring(0, eq).strip();
            if (key.isEmpty()) {
                throw InputException.at(source, n, 1, "missing key before '='");
            }
            String after = raw.substring(eq + 1);
            int lead = 0;
            while (lead < after.length() && Character.isWhitespace(after.charAt(lead))) {
                lead++;
            }
            String value = after.strip();
            Line previous = lines.get(key);
            if (previous != null) {
                throw InputException.at(source, n, 1, "duplicate key '" + key + "' (first at line " + previous.number() + ")");
            }
            lines.put(key, new Line(n, key, value, eq + 2 + lead));
        }
    }

    /** Every key must be one of the documented forms, naming listed maps and placements. */
    private void checkKeys(Set<String> mapNames, Set<String> placements) {
        for (Line l : lines.values()) {
            String k = l.key();
            if (TOP.contains(k)) {
                if (l.value().isEmpty() && !k.equals("description")) {
                    throw at(l, 0, "'" + k + "' needs a value");
                }
                continue;
            }
            String[] parts = k.split("\\.", -1);
            if (parts[0].equals("param") && parts.length >= 2 && !k.substring(6).isEmpty()) {
                continue;
            }
            if (parts[0].equals("map") && (parts.length == 3 || parts.length == 4)) {
                if (!mapNames.contains(parts[1])) {
                    throw at(l, 1, "map '" + parts[1] + "' is not listed on the 'maps' line (line " + require("maps").number() + ")");
                }
                if (parts.length == 3 && parts[2].equals("file")) {
                    continue;
                }
                if (parts.length == 4 && isRole(parts[3])) {
                    if (!placements.contains(parts[2])) {
                        throw at(l, 1, "placement '" + parts[2] + "' is not listed on the 'placements' line (line "
                                + require("placements").number() + ")");
                    }
                    continue;
                }
            }
            if (parts[0].equals("sweep") && parts.length == 3 && (parts[2].equals("distances") || isRole(parts[2]))) {
                if (!placements.contains(parts[1])) {
                    throw at(l, 1, "placement '" + parts[1] + "' is not listed on the 'placements' line (line "
                            + require("placements").number() + ")");
                }
                continue;
            }
            throw at(l, 1, "unknown key '" + k + "' (keys: " + KEYS + ")");
        }
    }

    private static boolean isRole(String s) {
        return s.equals(ROLES[0]) || s.equals(ROLES[1]) || s.equals(ROLES[2]);
    }

    private Line require(String key) {
        Line l = lines.get(key);
        if (l == null) {
            throw InputException.at(source, 0, 0, "missing line '" + key + " = ...'");
        }
        return l;
    }

    private List<String> names(Line l, String what) {
        List<String> out = new ArrayList<>();
        for (Token t : tokens(l)) {
            if (!NAME.matcher(t.text()).matches()) {
                throw at(l, t.column(), "'" + t.text() + "' is not a " + what + " name (letters, digits, '-' and '_')");
            }
            if (out.contains(t.text())) {
                throw at(l, t.column(), what + " '" + t.text() + "' listed twice");
            }
            out.add(t.text());
        }
        return out;
    }

    private List<Token> tokens(Line l) {
        List<Token> out = new ArrayList<>();
        String v = l.value();
        int i = 0;
        while (i < v.length()) {
            while (i < v.length() && Character.isWhitespace(v.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < v.length() && !Character.isWhitespace(v.charAt(i))) {
                i++;
            }
            if (i > start) {
                out.add(new Token(v.substring(start, i), l.valueColumn() + start));
            }
        }
        if (out.isEmpty()) {
            throw at(l, l.valueColumn(), "'" + l.key() + "' needs a value");
        }
        return out;
    }

    private int positiveInt(Line l) {
        List<Token> ts = tokens(l);
        if (ts.size() != 1) {
            throw at(l, ts.get(1).column(), "'" + l.key() + "' takes one number");
        }
        long v = number(l, ts.get(0).text(), ts.get(0).column());
        if (v < 1 || v > Integer.MAX_VALUE) {
            throw at(l, ts.get(0).column(), l.key() + " must be a positive integer, got " + ts.get(0).text());
        }
        return (int) v;
    }

    private long number(Line l, String text, int column) {
        try {
            return Long.parseLong(text);
        } catch (NumberFormatException e) {
            throw at(l, column, "'" + text + "' is not an integer");
        }
    }

    /** Integers and ranges {@code a..b} or {@code a..b/step}, in order, no repeats, each at least {@code min}. */
    private long[] longList(Line l, long min) {
        List<Long> out = new ArrayList<>();
        Set<Long> seen = new HashSet<>();
        for (Token t : tokens(l)) {
            String s = t.text();
            int dots = s.indexOf("..");
            long from;
            long to;
            long step = 1;
            if (dots < 0) {
                from = number(l, s, t.column());
                to = from;
            } else {
                from = number(l, s.substring(0, dots), t.column());
                String rest = s.substring(dots + 2);
                int slash = rest.indexOf('/');
                if (slash >= 0) {
                    step = number(l, rest.substring(slash + 1), t.column() + dots + 3 + slash);
                    rest = rest.substring(0, slash);
                }
                to = number(l, rest, t.column() + dots + 2);
                if (to < from || step < 1) {
                    throw at(l, t.column(), "range '" + s + "': expected a..b or a..b/step with a <= b and step >= 1");
                }
            }
            for (long v = from; v <= to; v += step) {
                if (v < min) {
                    throw at(l, t.column(), l.key() + " must not be below " + min + ", got " + v);
                }
                if (!seen.add(v)) {
                    throw at(l, t.column(), "value " + v + " listed twice");
                }
                out.add(v);
                if (out.size() > MAX_LIST) {
                    throw at(l, t.column(), "more than " + MAX_LIST + " values");
                }
                if (v > Long.MAX_VALUE - step) {
                    break;
                }
            }
        }
        return out.stream().mapToLong(Long::longValue).toArray();
    }

    private List<Ratio> ratios(Line l, int attackers) {
        List<Ratio> out = new ArrayList<>();
        for (Token t : tokens(l)) {
            Ratio r;
            try {
                r = Ratio.parse(t.text(), "ratio");
            } catch (InputException e) {
                throw at(l, t.column(), e.getMessage());
            }
            if (!r.divides(attackers)) {
                throw at(l, t.column(), "ratio " + r + " does not give a whole number of defenders for " + attackers + " attackers");
            }
            long defenders = (long) attackers * r.defenders() / r.attackers();
            if (defenders > MAX_AGENTS) {
                throw at(l, t.column(), "ratio " + r + " gives " + defenders + " defenders for " + attackers
                        + " attackers, more than " + MAX_AGENTS);
            }
            if (out.contains(r)) {
                throw at(l, t.column(), "ratio " + r + " listed twice");
            }
            out.add(r);
        }
        return out;
    }

    private Params params() {
        Map<String, String> values = new LinkedHashMap<>();
        Map<String, Parameter> known = new LinkedHashMap<>();
        for (Parameter p : Strategies.runParameters()) {
            known.put(p.key(), p);
        }
        for (Line l : lines.values()) {
            if (l.key().startsWith("param.")) {
                String key = l.key().substring(6);
                Parameter p = known.get(key);
                if (p == null) {
                    throw at(l, 7, Params.unknown(key, known.values()));
                }
                if (l.value().isEmpty()) {
                    throw at(l, l.valueColumn(), "parameter '" + key + "' needs a value");
                }
                try {
                    p.check(l.value()); // every value, whether or not the strategies run read it
                } catch (InputException e) {
                    throw at(l, l.valueColumn(), e.getMessage());
                }
                values.put(key, l.value());
            }
        }
        return Params.of(values);
    }

    private void sweep(String p, Map<String, int[]> distances, Map<String, int[][]> vectors) {
        Line dl = lines.get("sweep." + p + ".distances");
        int[][] v = new int[3][];
        for (int r = 0; r < 3; r++) {
            Line vl = lines.get("sweep." + p + "." + ROLES[r]);
            if (vl != null && dl == null) {
                throw at(vl, 1, "sweep." + p + "." + ROLES[r] + " without sweep." + p + ".distances");
            }
            v[r] = vl == null ? new int[] {0, 0} : vector(vl);
        }
        if (dl == null) {
            return;
        }
        long[] ds = longList(dl, 0);
        int[] out = new int[ds.length];
        for (int i = 0; i < ds.length; i++) {
            if (ds[i] > 100_000) {
                throw at(dl, dl.valueColumn(), "distance " + ds[i] + " is larger than any map");
            }
            out[i] = (int) ds[i];
        }
        distances.put(p, out);
        vectors.put(p, v);
    }

    private int[] vector(Line l) {
        String[] parts = l.value().split(",", -1);
        if (parts.length != 2) {
            throw at(l, l.valueColumn(), "expected dx,dy (cells moved per unit of distance), e.g. 1,0");
        }
        int[] v = new int[2];
        int col = l.valueColumn();
        for (int i = 0; i < 2; i++) {
            long n = number(l, parts[i].strip(), col);
            if (Math.abs(n) > 1000) {
                throw at(l, col, "vector component " + n + " is too large");
            }
            v[i] = (int) n;
            col += parts[i].length() + 1;
        }
        return v;
    }

    private Rect rect(Line l, GridMap map) {
        String[] parts = l.value().split(",", -1);
        if (parts.length != 4) {
            throw at(l, l.valueColumn(), "expected a rectangle x0,y0,x1,y1 (inclusive corners, x = column, y = row), found '"
                    + l.value() + "'");
        }
        int[] v = new int[4];
        int col = l.valueColumn();
        for (int i = 0; i < 4; i++) {
            String s = parts[i].strip();
            long n = number(l, s, col);
            if (n < Integer.MIN_VALUE || n > Integer.MAX_VALUE) {
                throw at(l, col, "'" + s + "' is out of range");
            }
            v[i] = (int) n;
            col += parts[i].length() + 1;
        }
        if (v[2] < v[0] || v[3] < v[1]) {
            throw at(l, l.valueColumn(), "rectangle " + l.value() + ": x1,y1 must not be smaller than x0,y0");
        }
        Rect r = new Rect(v[0], v[1], v[2], v[3]);
        if (!r.fits(map)) {
            throw at(l, l.valueColumn(), "rectangle " + r + " is off the map " + map.name() + " (" + map.width() + " x "
                    + map.height() + ": x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        return r;
    }

    private Rect move(Rect r, int[] v, int d, GridMap map, String m, String p, int role) {
        Rect moved = new Rect(r.x0() + v[0] * d, r.y0() + v[1] * d, r.x1() + v[0] * d, r.y1() + v[1] * d);
        if (!moved.fits(map)) {
            Line dl = lines.get("sweep." + p + ".distances");
            throw at(dl, dl.valueColumn(), "at distance " + d + " the " + ROLES[role] + " rectangle of map '" + m
                    + "' moves to " + moved + ", off the map (" + map.width() + " x " + map.height() + ")");
        }
        return moved;
    }

    /** docs/model.md §6: overlap means equal team rectangles, separated means disjoint ones. */
    private void checkPlacementKind(String p, Rect[] rects, Line[] rectLines) {
        if (p.equals("overlap") && !rects[0].equals(rects[1])) {
            throw at(rectLines[1], rectLines[1].valueColumn(), "placement 'overlap' needs the defenders' rectangle equal to the "
                    + "attackers' (" + rects[0] + ")");
        }
        if (p.equals("separated") && rects[0].intersects(rects[1])) {
            throw at(rectLines[1], rectLines[1].valueColumn(), "placement 'separated' needs the defenders' rectangle disjoint "
                    + "from the attackers' (" + rects[0] + ")");
        }
    }

    /**
     * Worst case over all seeds of the generator's draws (attackers, then defenders, then targets, each
     * from the free cells of its rectangle not used yet): fails when some seed could run out of cells.
     */
    private void capacity(GridMap map, Placement pl, int m, int n, Line[] rectLines, String mapName, String label) {
        Rect a = pl.attackers();
        Rect d = pl.defenders();
        Rect t = pl.targets();
        int freeA = a.freeCells(map).length;
        if (freeA < m) {
            throw at(rectLines[0], rectLines[0].valueColumn(), "map '" + mapName + "' placement '" + label + "': attackers' rectangle "
                    + a + " has " + freeA + " free cells, too few for " + m + " attackers");
        }
        int freeD = 0;
        int sharedAD = 0;
        for (int c : d.freeCells(map)) {
            freeD++;
            if (a.contains(map.x(c), map.y(c))) {
                sharedAD++;
            }
        }
        int leftD = freeD - Math.min(sharedAD, m);
        if (leftD < n) {
            throw at(rectLines[1], rectLines[1].valueColumn(), "map '" + mapName + "' placement '" + label + "': defenders' rectangle "
                    + d + " has " + freeD + " free cells" + (sharedAD > 0 ? ", " + Math.min(sharedAD, m) + " of which attackers may take" : "")
                    + ", too few for " + n + " defenders");
        }
        int freeT = 0;
        int inA = 0;
        int inD = 0;
        int inEither = 0;
        for (int c : t.freeCells(map)) {
            freeT++;
            boolean ia = a.contains(map.x(c), map.y(c));
            boolean id = d.contains(map.x(c), map.y(c));
            inA += ia ? 1 : 0;
            inD += id ? 1 : 0;
            inEither += ia || id ? 1 : 0;
        }
        int used = Math.min(inEither, Math.min(inA, m) + Math.min(inD, n));
        if (freeT - used < m) {
            throw at(rectLines[2], rectLines[2].valueColumn(), "map '" + mapName + "' placement '" + label + "': targets' rectangle "
                    + t + " has " + freeT + " free cells" + (used > 0 ? ", " + used + " of which starts may take" : "")
                    + ", too few for " + m + " targets");
        }
    }

    private String defaultName() {
        String s = source.replace('\\', '/');
        s = s.substring(s.lastIndexOf('/') + 1);
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(0, dot) : s;
    }

    private String where(Line l) {
        return source + ":" + l.number();
    }

    private InputException at(Line l, int column, String message) {
        return InputException.at(source, l.number(), column, message);
    }
}
