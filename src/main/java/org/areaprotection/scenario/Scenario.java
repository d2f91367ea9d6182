package org.areaprotection.scenario;

import org.areaprotection.TextFiles;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.areaprotection.Digest;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.Semantics;

/**
 * An experiment read from a scenario file (format in README.md, "Maps and scenarios"): the maps, per
 * map and placement the three rectangles, the ratios, the number of attackers, the seeds, the steps,
 * the strategies and their parameters. Immutable once parsed.
 *
 * <p>Its {@link #cells()} are every (map, placement, ratio), sweeps expanded to one cell per distance;
 * an experiment runs each cell for each seed and each strategy. The parser guarantees that every cell's
 * rectangles lie on its map and hold their agents for every seed, so {@link #instance} never fails on
 * a parsed scenario.
 *
 * <pre>{@code
 * Scenario s = Scenario.load(Path.of("scenarios/paper.scenario"));
 * for (Cell cell : s.cells()) {
 *     for (long seed : s.seeds()) {
 *         Instance inst = cell.instance(seed);      // pure function of (cell, seed)
 *         ...
 *     }
 * }
 * Instance one = s.instance("dark-forest", "separated", Ratio.parse("1:2", "ratio"), 3);
 * }</pre>
 */
public final class Scenario {
    /**
     * Finds the map a {@code map.NAME.file} line names.
     */
    @FunctionalInterface
    public interface MapSource {
        /**
         * @param path  the value of the line, as written
         * @param where {@code file:line} of the line, for messages
         * @throws InputException when the map cannot be found or read
         */
        GridMap load(String path, String where);
    }

    private final String source;
    private final String name;
    private final String description;
    private final int attackers;
    private final int steps;
    private final long[] seeds;
    private final List<Ratio> ratios;
    private final List<String> strategies;
    private final String strategiesWhere;
    private final List<String> attackerStrategies;
    private final Params params;
    private final List<String> mapNames;
    private final Map<String, GridMap> maps;
    private final Map<String, String> mapFiles;
    private final List<String> placements;
    private final List<Cell> cells;
    private final String digest;
    private Semantics semantics = Semantics.STANDARD;

    Scenario(String source, String name, String description, int attackers, int steps, long[] seeds, List<Ratio> ratios,
            List<String> strategies, String strategiesWhere, List<String> attackerStrategies, Params params, List<String> mapNames, Map<String, GridMap> maps,
            Map<String, String> mapFiles, List<String> placements, List<Cell> cells, String settings) {
        this.source = source;
        this.name = name;
        this.description = description;
        this.attackers = attackers;
        this.steps = steps;
        this.seeds = seeds.clone();
        this.ratios = List.copyOf(ratios);
        this.strategies = List.copyOf(strategies);
        this.strategiesWhere = strategiesWhere;
        this.attackerStrategies = List.copyOf(attackerStrategies);
        this.params = params;
        this.mapNames = List.copyOf(mapNames);
        this.maps = Map.copyOf(maps);
        this.mapFiles = Map.copyOf(mapFiles);
        this.placements = List.copyOf(placements);
        this.cells = List.copyOf(cells);
        Digest d = new Digest().add(settings);
        for (String m : this.mapNames) {
            d.add(m + " " + maps.get(m).width() + "x" + maps.get(m).height() + "\n").add(maps.get(m).passability());
        }
        this.digest = d.text();
    }

    /**
     * Reads a scenario file; {@code map.NAME.file} paths are relative to the file's folder.
     *
     * @throws InputException naming file and line of the first problem
     */
    public static Scenario load(Path file) {
        Objects.requireNonNull(file, "file");
        String text = TextFiles.read(file, StandardCharsets.UTF_8);
        Path dir = file.toAbsolutePath().getParent();
        return parse(file.toString(), text, relativeTo(dir));
    }

    /**
     * Parses scenario text.
     *
     * @param source names the text in messages (usually its file name)
     * @param maps   finds the maps that {@code map.NAME.file} lines name
     * @throws InputException naming source and line of the first problem
     */
    public static Scenario parse(String source, String text, MapSource maps) {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(text, "text");
        Objects.requireNonNull(maps, "maps");
        return new ScenarioParser(source, text, maps).parse();
    }

    /** A map source that resolves paths against {@code dir} and loads them with {@link GridMap#load}. */
    public static MapSource relativeTo(Path dir) {
        Objects.requireNonNull(dir, "dir");
        return (path, where) -> {
            Path p = dir.resolve(path).normalize();
            if (!Files.isRegularFile(p)) {
                throw new InputException(where + ": map file " + path + " not found (looked at " + p + ")");
            }
            return GridMap.load(p);
        };
    }

    /** The file (or other source) the scenario was read from, as used in messages. */
    /**
     * A digest ({@code sha256:HEX}) of what the scenario defines: its key = value lines, whatever their
     * order and comments, and the passability of its maps, so that a batch record sees another scenario,
     * or the same scenario on an edited map. Equal digests mean the same runs.
     */
    public String digest() {
        return digest;
    }

    public String source() {
        return source;
    }

    /** The {@code name} line, by default the file name without its extension. */
    public String name() {
        return name;
    }

    /** The {@code description} line, or an empty string. */
    public String description() {
        return description;
    }

    public int attackers() {
        return attackers;
    }

    public int steps() {
        return steps;
    }

    /** The seeds in file order (a copy). */
    public long[] seeds() {
        return seeds.clone();
    }

    public List<Ratio> ratios() {
        return ratios;
    }

    /** Strategy names as written; see {@link #requireKnownStrategies}. */
    public List<String> strategies() {
        return strategies;
    }

    /**
     * The {@code attacker-strategies} line: the attackers' strategies each (cell, seed, strategy) is
     * crossed with; empty when the line is absent (a one-sided experiment, the attackers {@code fixed}).
     */
    public List<String> attackerStrategies() {
        return attackerStrategies;
    }

    /** The {@code semantics = standard|prototype} line (default standard): the model every run plays under. */
    public Semantics semantics() {
        return semantics;
    }

    /** Sets the semantics; only the parser calls it, before the scenario is handed out. */
    Scenario withSemantics(Semantics s) {
        this.semantics = Objects.requireNonNull(s, "semantics");
        return this;
    }

    /** The {@code param.KEY = VALUE} lines as parameters of every run. */
    public Params params() {
        return params;
    }

    /** Map names in the order of the {@code maps} line. */
    public List<String> mapNames() {
        return mapNames;
    }

    /**
     * @throws InputException for a name not in {@link #mapNames()}
     */
    public GridMap map(String mapName) {
        GridMap m = maps.get(mapName);
        if (m == null) {
            throw new InputException(source + ": no map '" + mapName + "' (maps: " + String.join(", ", mapNames) + ")");
        }
        return m;
    }

    /**
     * The path on the {@code map.NAME.file} line, as written (relative to the scenario file's folder for
     * {@link #load}).
     *
     * @throws InputException for a name not in {@link #mapNames()}
     */
    public String mapFile(String mapName) {
        map(mapName);
        return mapFiles.get(mapName);
    }

    /** Placement names in the order of the {@code placements} line (sweeps without distance). */
    public List<String> placements() {
        return placements;
    }

    /** Every cell: maps in order, then placements (a sweep's distances in order), then ratios. */
    public List<Cell> cells() {
        return cells;
    }

    /** Number of runs of the whole experiment: cells x seeds x strategies. */
    public long runs() {
        return (long) cells.size() * seeds.length * strategies.size() * Math.max(1, attackerStrategies.size());
    }

    /** The cells of one map and placement label (every ratio). */
    public List<Cell> cells(String mapName, String placementLabel) {
        map(mapName);
        List<Cell> out = new ArrayList<>();
        for (Cell c : cells) {
            if (c.mapName().equals(mapName) && c.placementLabel().equals(placementLabel)) {
                out.add(c);
            }
        }
        if (out.isEmpty()) {
            throw new InputException(source + ": map '" + mapName + "' has no placement '" + placementLabel
                    + "' (placements: " + String.join(", ", placementLabels()) + ")");
        }
        return out;
    }

    /**
     * The cell of a map, placement label ({@code overlap}, {@code side-by-side@20}) and ratio.
     *
     * @throws InputException naming the choices when there is no such cell
     */
    public Cell cell(String mapName, String placementLabel, Ratio ratio) {
        Objects.requireNonNull(ratio, "ratio");
        for (Cell c : cells(mapName, placementLabel)) {
            if (c.ratio().equals(ratio)) {
                return c;
            }
        }
        List<String> rs = ratios.stream().map(Ratio::toString).toList();
        throw new InputException(source + ": no ratio " + ratio + " (ratios: " + String.join(", ", rs) + ")");
    }

    /** The instance of one cell for one seed: {@code cell(mapName, placementLabel, ratio).instance(seed)}. */
    public Instance instance(String mapName, String placementLabel, Ratio ratio, long seed) {
        return cell(mapName, placementLabel, ratio).instance(seed);
    }

    /** Distinct placement labels in cell order (sweeps expanded). */
    public List<String> placementLabels() {
        List<String> out = new ArrayList<>();
        for (Cell c : cells) {
            if (!out.contains(c.placementLabel())) {
                out.add(c.placementLabel());
            }
        }
        return out;
    }

    /**
     * Checks the {@code strategies} line against the names a registry knows.
     *
     * @throws InputException naming the line and the unknown name
     */
    public void requireKnownStrategies(Collection<String> known) {
        for (String s : strategies) {
            if (!known.contains(s)) {
                throw new InputException(strategiesWhere + ": unknown strategy '" + s + "' (known: " + String.join(", ", known) + ")");
            }
        }
    }

    @Override
    public String toString() {
        return name + " (" + source + "): " + cells.size() + " cells x " + seeds.length + " seeds x " + strategies.size()
                + " strategies";
    }
}
