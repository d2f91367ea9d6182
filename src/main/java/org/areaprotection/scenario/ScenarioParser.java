package org.areaprotection.scenario;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Pattern;
import org.areaprotection.InputException;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.ScenarioLines.Line;
import org.areaprotection.scenario.ScenarioLines.Token;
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
    private static final Pattern STRATEGY = Pattern.compile("[A-Za-z0-9_.-]+");
    private static final Set<String> TOP = Set.of("name", "description", "attackers", "steps", "seeds", "ratios",
            "strategies", "attacker-strategies", "placements", "maps", "semantics");
    private static final String KEYS = "name, description, attackers, steps, seeds, ratios, strategies, attacker-strategies, "
            + "placements, maps, semantics, "
            + "map.NAME.file, map.NAME.PLACEMENT.attackers|defenders|targets, "
            + "sweep.PLACEMENT.distances|attackers|defenders|targets, param.KEY";
    /** Most defenders a ratio may give: a count that fits an int (the map check comes later, per cell). */
    private static final long MAX_AGENTS = Integer.MAX_VALUE;

    private final String source;
    private final Scenario.MapSource mapSource;
    private final ScenarioLines lines;

    ScenarioParser(String source, String text, Scenario.MapSource mapSource) {
        this.source = source;
        this.lines = new ScenarioLines(source, text);
        this.mapSource = mapSource;
    }

    Scenario parse() {
        List<String> mapNames = lines.names(lines.require("maps"), "map");
        List<String> placements = lines.names(lines.require("placements"), "placement");
        checkKeys(new HashSet<>(mapNames), new HashSet<>(placements));

        int attackers = lines.positiveInt(lines.require("attackers"));
        int steps = lines.positiveInt(lines.require("steps"));
        long[] seeds = lines.longList(lines.require("seeds"), Long.MIN_VALUE);
        List<Ratio> ratios = ratios(lines.require("ratios"), attackers);
        Line strategyLine = lines.require("strategies");
        List<String> strategies = new ArrayList<>();
        for (Token t : lines.tokens(strategyLine)) {
            if (!STRATEGY.matcher(t.text()).matches()) {
                throw lines.at(strategyLine, t.column(), "'" + t.text() + "' is not a strategy name");
            }
            if (strategies.contains(t.text())) {
                throw lines.at(strategyLine, t.column(), "strategy '" + t.text() + "' listed twice");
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
                throw lines.at(lines.require("maps"), 0, "map '" + m + "' has no line map." + m + ".file = PATH");
            }
            GridMap map = mapSource.load(fileLine.value(), lines.where(fileLine));
            maps.put(m, map);
            mapFiles.put(m, fileLine.value());
            for (String p : placements) {
                Line[] rectLines = new Line[3];
                Rect[] rects = new Rect[3];
                for (int r = 0; r < 3; r++) {
                    String key = "map." + m + "." + p + "." + ROLES[r];
                    rectLines[r] = lines.get(key);
                    if (rectLines[r] == null) {
                        throw lines.at(fileLine, 0, "missing rectangle " + key + " = x0,y0,x1,y1 (map '" + m + "', placement '" + p + "')");
                    }
                    rects[r] = PlacementRules.rect(lines, rectLines[r], map);
                }
                PlacementRules.checkPlacementKind(lines, p, rects, rectLines);
                int[] ds = distances.get(p);
                for (int d : ds == null ? new int[] {-1} : ds) {
                    Rect[] moved = rects.clone();
                    if (d >= 0) {
                        for (int r = 0; r < 3; r++) {
                            moved[r] = PlacementRules.move(lines, rects[r], vectors.get(p)[r], d, map, m, p, r);
                        }
                    }
                    Placement placement = new Placement(moved[0], moved[1], moved[2]);
                    PlacementRules.capacity(lines, map, placement, attackers, maxDefenders, rectLines, m, d < 0 ? p : p + "@" + d);
                    for (Ratio ratio : ratios) {
                        cells.add(new Cell(m, map, p, d, ratio, attackers, ratio.defendersFor(attackers), steps, placement,
                                lines.where(rectLines[0])));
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
                throw lines.at(semanticsLine, semanticsLine.valueColumn(), e.getMessage());
            }
        }
        return new Scenario(source, name, descLine == null ? "" : descLine.value(), attackers, steps, seeds, ratios,
                strategies, lines.where(strategyLine), attackerStrategies, params, mapNames, maps, mapFiles, placements, cells,
                lines.settingsText()).withSemantics(semantics);
    }

    /** The optional {@code attacker-strategies} line: registered names, each once; empty when absent. */
    private List<String> attackerStrategies() {
        Line line = lines.get("attacker-strategies");
        List<String> out = new ArrayList<>();
        if (line == null) {
            return out;
        }
        for (Token t : lines.tokens(line)) {
            if (!AttackerStrategies.known(t.text())) {
                throw lines.at(line, t.column(), AttackerStrategies.unknown(t.text()));
            }
            if (out.contains(t.text())) {
                throw lines.at(line, t.column(), "attacker strategy '" + t.text() + "' listed twice");
            }
            out.add(t.text());
        }
        return out;
    }

    /** Every key must be one of the documented forms, naming listed maps and placements. */
    private void checkKeys(Set<String> mapNames, Set<String> placements) {
        for (Line l : lines.values()) {
            String k = l.key();
            if (TOP.contains(k)) {
                if (l.value().isEmpty() && !k.equals("description")) {
                    throw lines.at(l, 0, "'" + k + "' needs a value");
                }
                continue;
            }
            String[] parts = k.split("\\.", -1);
            if (parts[0].equals("param") && parts.length >= 2 && !k.substring(6).isEmpty()) {
                continue;
            }
            if (parts[0].equals("map") && (parts.length == 3 || parts.length == 4)) {
                if (!mapNames.contains(parts[1])) {
                    throw lines.at(l, 1, "map '" + parts[1] + "' is not listed on the 'maps' line (line " + lines.require("maps").number() + ")");
                }
                if (parts.length == 3 && parts[2].equals("file")) {
                    continue;
                }
                if (parts.length == 4 && isRole(parts[3])) {
                    if (!placements.contains(parts[2])) {
                        throw lines.at(l, 1, "placement '" + parts[2] + "' is not listed on the 'placements' line (line "
                                + lines.require("placements").number() + ")");
                    }
                    continue;
                }
            }
            if (parts[0].equals("sweep") && parts.length == 3 && (parts[2].equals("distances") || isRole(parts[2]))) {
                if (!placements.contains(parts[1])) {
                    throw lines.at(l, 1, "placement '" + parts[1] + "' is not listed on the 'placements' line (line "
                            + lines.require("placements").number() + ")");
                }
                continue;
            }
            throw lines.at(l, 1, "unknown key '" + k + "' (keys: " + KEYS + ")");
        }
    }

    private static boolean isRole(String s) {
        return s.equals(ROLES[0]) || s.equals(ROLES[1]) || s.equals(ROLES[2]);
    }

    private List<Ratio> ratios(Line l, int attackers) {
        List<Ratio> out = new ArrayList<>();
        for (Token t : lines.tokens(l)) {
            Ratio r;
            try {
                r = Ratio.parse(t.text(), "ratio");
            } catch (InputException e) {
                throw lines.at(l, t.column(), e.getMessage());
            }
            if (!r.divides(attackers)) {
                throw lines.at(l, t.column(), "ratio " + r + " does not give a whole number of defenders for " + attackers + " attackers");
            }
            long defenders = (long) attackers * r.defenders() / r.attackers();
            if (defenders > MAX_AGENTS) {
                throw lines.at(l, t.column(), "ratio " + r + " gives " + defenders + " defenders for " + attackers
                        + " attackers, more than " + MAX_AGENTS);
            }
            if (out.contains(r)) {
                throw lines.at(l, t.column(), "ratio " + r + " listed twice");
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
                    throw lines.at(l, 7, Params.unknown(key, known.values()));
                }
                if (l.value().isEmpty()) {
                    throw lines.at(l, l.valueColumn(), "parameter '" + key + "' needs a value");
                }
                try {
                    p.check(l.value()); // every value, whether or not the strategies run read it
                } catch (InputException e) {
                    throw lines.at(l, l.valueColumn(), e.getMessage());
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
                throw lines.at(vl, 1, "sweep." + p + "." + ROLES[r] + " without sweep." + p + ".distances");
            }
            v[r] = vl == null ? new int[] {0, 0} : lines.vector(vl);
        }
        if (dl == null) {
            return;
        }
        long[] ds = lines.longList(dl, 0);
        int[] out = new int[ds.length];
        for (int i = 0; i < ds.length; i++) {
            if (ds[i] > 100_000) {
                throw lines.at(dl, dl.valueColumn(), "distance " + ds[i] + " is larger than any map");
            }
            out[i] = (int) ds[i];
        }
        distances.put(p, out);
        vectors.put(p, v);
    }

    private String defaultName() {
        String s = source.replace('\\', '/');
        s = s.substring(s.lastIndexOf('/') + 1);
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(0, dot) : s;
    }

}
