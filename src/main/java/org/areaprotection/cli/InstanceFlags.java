package org.areaprotection.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import org.areaprotection.Echo;
import org.areaprotection.InputException;
import org.areaprotection.OutputSet;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.instance.InstanceBuilder;
import org.areaprotection.instance.InstanceFile;
import org.areaprotection.instance.PrototypeFile;
import org.areaprotection.instance.ScenFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;

/**
 * The {@code run} flags that take a concrete instance from a file instead of drawing one:
 * {@code --instance FILE} (an instance file or a 2017-prototype file), {@code --scen FILE} with
 * {@code --attackers N} and defenders from {@code --defender-area} or {@code --defender-scen FILE}, and
 * {@code --save-instance FILE}. Flags that the chosen source makes meaningless are rejected rather than
 * ignored.
 */
final class InstanceFlags {
    static final String HELP = """
              --instance FILE        play the instance in FILE (an instance file, or a 2017-prototype map
                                     with an Agents: block; see README "Instance files"); --map overrides
                                     the map it names, --steps its steps; the seed then only drives the
                                     strategy and the movers' tie-breaks
              --scen FILE            attackers from a MovingAI .scen file: the first --attackers lines'
                                     starts and goals; --map defaults to the map the file names
              --defender-scen FILE   with --scen: the defenders' starts from this .scen's first --defenders
                                     lines (the lines after the attackers' when it is the --scen file);
                                     otherwise defenders are drawn from --defender-area (default: whole map)
              --save-instance FILE   write the concrete instance played (README "Instance files"); also
                                     with --scenario
              --instance-format F    what --save-instance writes: instance (default, every agent), scen
                                     (the attackers as a MovingAI version 1 .scen; a .scen has no defenders)
                                     or prototype (the exact input of the authors' 2017 prototype: map
                                     grid, Agents: block)
            """;

    private final Instance instance;
    private final GridMap map;
    private final Path mapFile;

    private InstanceFlags(Instance instance, GridMap map, Path mapFile) {
        this.instance = instance;
        this.map = instance != null ? instance.map() : map;
        this.mapFile = mapFile;
    }

    /** Declares the flags on {@code args}. */
    static Args declare(Args args) {
        return args.option("--instance").option("--scen").option("--defender-scen").option("--save-instance")
                .option("--instance-format");
    }

    /** Reads the instance named by {@code --instance} or {@code --scen}; {@link #instance()} is null when neither is given. */
    static InstanceFlags read(Args args, long seed) {
        GridMap map = args.has("--map") ? GridMap.load(Path.of(args.get("--map", null))) : null;
        Path mapFile = map == null ? null : Path.of(args.get("--map", null));
        if (args.has("--instance")) {
            forbid(args, "--instance", "--scen", "--defender-scen", "--attackers", "--defenders", "--attacker-area",
                    "--defender-area", "--target-area");
            InstanceFile.Loaded loaded = InstanceFile.read(Path.of(args.get("--instance", null)), map);
            Instance inst = loaded.instance();
            if (args.has("--steps")) {
                inst = inst.withSteps(args.getInt("--steps", inst.steps(), 0));
            }
            return new InstanceFlags(inst, null, map != null ? mapFile : loaded.mapFile());
        }
        if (args.has("--scen")) {
            forbid(args, "--scen", "--attacker-area", "--target-area");
            if (args.has("--defender-scen") && args.has("--defender-area")) {
                throw new InputException("give either --defender-scen or --defender-area, not both");
            }
            Path scenPath = Path.of(args.get("--scen", null));
            ScenFile scen = ScenFile.read(scenPath);
            if (map == null) {
                mapFile = scen.mapFile();
                map = GridMap.load(mapFile);
            }
            int attackers = args.getInt("--attackers", 100, 0);
            int defenders = args.getInt("--defenders", 100, 0);
            InstanceBuilder b = new InstanceBuilder(map).steps(args.getInt("--steps", InstanceBuilder.DEFAULT_STEPS, 0));
            scen.addAttackers(b, 0, attackers);
            if (args.has("--defender-scen")) {
                Path dPath = Path.of(args.get("--defender-scen", null));
                boolean same = sameFile(scenPath, dPath);
                (same ? scen : ScenFile.read(dPath)).addDefenders(b, same ? attackers : 0, defenders);
                return new InstanceFlags(b.build(), null, mapFile);
            }
            Instance withoutDefenders = b.build();
            Rect area = args.has("--defender-area") ? Rect.parse(args.get("--defender-area", null), "--defender-area")
                    : new Rect(0, 0, map.width() - 1, map.height() - 1);
            for (int c : InstanceGenerator.drawDefenders(withoutDefenders, area, defenders, seed, "--defender-area")) {
                b.defender(map.x(c), map.y(c));
            }
            return new InstanceFlags(b.build(), null, mapFile);
        }
        if (args.has("--defender-scen")) {
            throw new InputException("--defender-scen needs --scen (the attackers' scenario)");
        }
        return new InstanceFlags(null, map, mapFile);
    }

    /** The instance from the files; null when the generator should draw one. */
    Instance instance() {
        return instance;
    }

    /** The map to play on: the instance's, or the {@code --map} one (required when no file gives an instance). */
    GridMap map(Args args) {
        if (map == null) {
            args.require("--map");
        }
        return map;
    }

    /** Stages {@code --save-instance}, if given, in {@code outputs}, recording the map relative to the instance file. */
    void save(Args args, Instance played, OutputSet outputs) {
        save(args, played, mapFile, outputs);
    }

    /**
     * Stages {@code --save-instance}, if given, in {@code outputs}, in the {@code --instance-format} chosen;
     * {@code mapFile} is the played map's file (null: record the map by its name). Prints nothing; refuses
     * a format flag without {@code --save-instance}.
     */
    static void save(Args args, Instance played, Path mapFile, OutputSet outputs) {
        String format = args.get("--instance-format", "instance");
        if (!format.equals("instance") && !format.equals("scen") && !format.equals("prototype")) {
            throw new InputException("--instance-format: expected instance, scen or prototype, got " + Echo.quote(format));
        }
        if (!args.has("--save-instance")) {
            if (args.has("--instance-format")) {
                throw new InputException("--instance-format needs --save-instance FILE");
            }
            return;
        }
        Path file = Path.of(args.get("--save-instance", null));
        if (format.equals("scen")) {
            ScenFile.save(played, mapFile != null ? mapFile : Path.of(played.map().name()), file, outputs);
        } else if (format.equals("prototype")) {
            outputs.writeText(file, PrototypeFile.format(played));
        } else if (mapFile != null) {
            InstanceFile.save(played, mapFile, file, outputs);
        } else {
            InstanceFile.save(played, file, outputs);
        }
    }

    private static void forbid(Args args, String source, String... flags) {
        for (String f : flags) {
            if (args.has(f)) {
                throw new InputException(f + " does not go with " + source
                        + (source.equals("--instance") ? " (the file fixes every agent)" : ""));
            }
        }
    }

    private static boolean sameFile(Path a, Path b) {
        try {
            return Files.isSameFile(a, b);
        } catch (java.io.IOException e) {
            return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
        }
    }
}
