package org.areaprotection.cli;

import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Ratio;
import org.areaprotection.scenario.Scenario;

/**
 * The flags that pick one cell of a scenario file, shared by {@code run} and {@code render}:
 * {@code --scenario FILE --map-name NAME --placement P --ratio D:A}. A flag may be left out when the
 * scenario offers only one choice for it.
 */
final class ScenarioFlags {
    static final String SCENARIO = "--scenario";
    static final String MAP_NAME = "--map-name";
    static final String PLACEMENT = "--placement";
    static final String RATIO = "--ratio";

    /** The flags' lines for a command's --help; render takes no ratio and draws a whole sweep. */
    static String help(boolean forRender) {
        return """
                  --scenario FILE        take %s from one cell of a scenario file
                  --map-name NAME        the map of the cell (may be left out if the scenario has one map)
                  --placement P          overlap, separated, or %s
                                         (may be left out if there is only one)
                """.formatted(forRender ? "the map and rectangles" : "map, counts, rectangles and steps",
                forRender ? "a sweep's NAME (every position) or NAME@DISTANCE" : "a sweep's NAME@DISTANCE such as side-by-side@20")
                + (forRender ? "" : "  --ratio D:A            defenders:attackers, e.g. 1:2 (may be left out if there is only one)\n");
    }

    private ScenarioFlags() {
    }

    static Args declare(Args args) {
        return args.option(SCENARIO).option(MAP_NAME).option(PLACEMENT).option(RATIO);
    }

    /** Flags that only make sense with --scenario are an error without it; flags it replaces, with it. */
    static void checkCombination(Args args, List<String> replacedByScenario) {
        if (args.has(SCENARIO)) {
            for (String f : replacedByScenario) {
                if (args.has(f)) {
                    throw new InputException(f + " cannot be combined with " + SCENARIO + " (the scenario cell defines it)");
                }
            }
        } else {
            for (String f : List.of(MAP_NAME, PLACEMENT, RATIO)) {
                if (args.has(f)) {
                    throw new InputException(f + " needs " + SCENARIO + " FILE");
                }
            }
        }
    }

    static Scenario scenario(Args args) {
        return Scenario.load(Path.of(args.require(SCENARIO)));
    }

    static String mapName(Args args, Scenario s) {
        return choose(args, MAP_NAME, s.mapNames(), s);
    }

    static String placement(Args args, Scenario s, List<String> labels) {
        return choose(args, PLACEMENT, labels, s);
    }

    /** The one cell the flags name. */
    static Cell cell(Args args, Scenario s) {
        String map = mapName(args, s);
        String placement = placement(args, s, s.placementLabels());
        List<String> ratios = s.ratios().stream().map(Ratio::toString).toList();
        Ratio ratio = Ratio.parse(choose(args, RATIO, ratios, s), RATIO);
        return s.cell(map, placement, ratio);
    }

    /** The scenario's parameters with --param flags on top. */
    static Params params(Scenario s, Params flags) {
        Params p = s.params();
        for (var e : flags.asMap().entrySet()) {
            p = p.with(e.getKey(), e.getValue());
        }
        return p;
    }

    private static String choose(Args args, String flag, List<String> choices, Scenario s) {
        String v = args.get(flag, null);
        if (v != null) {
            return v;
        }
        if (choices.size() == 1) {
            return choices.get(0);
        }
        throw new InputException("missing " + flag + ": " + s.source() + " offers " + String.join(", ", choices));
    }
}
