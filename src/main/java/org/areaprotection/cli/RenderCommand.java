package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.render.MapPicture;
import org.areaprotection.render.MapPicture.Role;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Placement;

/** {@code render}: a PNG picture of a map, with the rectangles of a placement if one is given. */
final class RenderCommand implements Command {
    @Override
    public String name() {
        return "render";
    }

    @Override
    public String summary() {
        return "draw a map and a placement's rectangles as a PNG picture";
    }

    @Override
    public String help() {
        return """
                usage: render --map FILE [areas] --png OUT
                       render --scenario FILE [--map-name NAME] [--placement P] [--map FILE] --png OUT

                Draws the map (trees green, water blue, swamp tan, walls dark) with the attackers' area
                in red, the defenders' in blue (just inside the attackers' when they share it) and the
                targets' in orange, and writes it as PNG. For a sweep placement named without a distance
                (e.g. --placement side-by-side) every position of the moving rectangles is drawn, the
                first one filled and the others as thin outlines.

                  --map FILE             MovingAI .map file (with --scenario: default the cell's map)
                  --attacker-area x0,y0,x1,y1   corners inclusive, x = column, y = row (without --scenario)
                  --defender-area x0,y0,x1,y1
                  --target-area x0,y0,x1,y1
                  --png OUT              the picture to write (required)
                  --scale N              pixels per cell, 1..64 (default: about 720 pixels on the longer side)
                  --title TEXT           the line above the map (default: map and placement; "" for none)
                  --no-legend            leave out the legend under the map
                  --frame x0,y0,x1,y1    also outline this rectangle in black and white (e.g. a crop window)
                """ + ScenarioFlags.help(true);
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("render").option("--map").option("--attacker-area").option("--defender-area")
                .option("--target-area").option("--frame").option("--png").option("--scale").option("--title").flag("--no-legend");
        ScenarioFlags.declare(args).parse(argList);
        if (!args.positional().isEmpty()) {
            throw new InputException("unexpected argument '" + args.positional().get(0) + "' (see: render --help)");
        }
        ScenarioFlags.checkCombination(args, List.of("--attacker-area", "--defender-area", "--target-area"));
        if (args.has(ScenarioFlags.RATIO)) {
            throw new InputException("--ratio does not change the rectangles; leave it out of render");
        }
        Path png = Path.of(args.require("--png"));
        int scale = args.getInt("--scale", 0, 1);
        if (scale > 64) {
            throw new InputException("--scale " + scale + ": at most 64 pixels per cell");
        }
        Path mapPath;
        GridMap map;
        List<Placement> placements = new ArrayList<>();
        String title;
        if (args.has(ScenarioFlags.SCENARIO)) {
            Path scenarioPath = Path.of(args.require(ScenarioFlags.SCENARIO));
            Scenario s = Scenario.load(scenarioPath);
            String mapName = ScenarioFlags.mapName(args, s);
            if (args.has("--map")) {
                mapPath = Path.of(args.get("--map", null));
                map = GridMap.load(mapPath);
            } else {
                mapPath = scenarioPath.toAbsolutePath().getParent().resolve(s.mapFile(mapName)).normalize();
                map = s.map(mapName);
            }
            List<String> choices = new ArrayList<>(s.placements());
            for (String label : s.placementLabels()) {
                if (!choices.contains(label)) {
                    choices.add(label);
                }
            }
            String label = ScenarioFlags.placement(args, s, s.placements());
            List<Integer> distances = new ArrayList<>();
            for (Cell c : s.cells()) {
                if (c.mapName().equals(mapName) && (c.placementLabel().equals(label) || c.placement().equals(label))
                        && (placements.isEmpty() || !placements.get(placements.size() - 1).equals(c.areas()))) {
                    placements.add(c.areas());
                    if (c.isSweep()) {
                        distances.add(c.distance());
                    }
                }
            }
            if (placements.isEmpty()) {
                throw new InputException(s.source() + ": map '" + mapName + "' has no placement '" + label + "' (placements: "
                        + String.join(", ", choices) + ")");
            }
            for (Placement p : placements) {
                for (Rect r : List.of(p.attackers(), p.defenders(), p.targets())) {
                    if (!r.fits(map)) {
                        throw new InputException(s.source() + ": rectangle " + r + " of " + mapName + " " + label + " is off "
                                + mapPath + " (" + map.width() + " x " + map.height() + ")");
                    }
                }
            }
            title = mapName + " (" + map.width() + " x " + map.height() + "), " + label
                    + (distances.size() > 1 ? " at distances " + distances.get(0) + ".." + distances.get(distances.size() - 1) : "");
        } else {
            mapPath = Path.of(args.require("--map"));
            map = GridMap.load(mapPath);
            Rect a = area(args, "--attacker-area", map);
            Rect d = area(args, "--defender-area", map);
            Rect t = area(args, "--target-area", map);
            title = map.name() + " (" + map.width() + " x " + map.height() + ")";
            MapPicture picture = picture(args, map, mapPath, scale, title);
            if (a != null) {
                picture.area(Role.ATTACKERS, a);
            }
            if (d != null) {
                picture.area(Role.DEFENDERS, d);
            }
            if (t != null) {
                picture.area(Role.TARGETS, t);
            }
            return write(picture, png, out);
        }
        MapPicture picture = picture(args, map, mapPath, scale, title);
        Placement first = placements.get(0);
        for (int i = 1; i < placements.size(); i++) {
            Placement p = placements.get(i);
            faintIfMoved(picture, Role.ATTACKERS, first.attackers(), p.attackers());
            faintIfMoved(picture, Role.DEFENDERS, first.defenders(), p.defenders());
            faintIfMoved(picture, Role.TARGETS, first.targets(), p.targets());
        }
        picture.placement(first);
        return write(picture, png, out);
    }

    private static MapPicture picture(Args args, GridMap map, Path mapPath, int scale, String defaultTitle) {
        String title = args.get("--title", defaultTitle);
        MapPicture picture = MapPicture.of(map).terrain(map.terrain()).scale(scale)
                .title(title.isEmpty() ? null : title).legend(!args.has("--no-legend"));
        Rect frame = area(args, "--frame", map);
        if (frame != null) {
            picture.frame(frame);
        }
        return picture;
    }

    private static void faintIfMoved(MapPicture picture, Role role, Rect first, Rect other) {
        if (!other.equals(first)) {
            picture.faintArea(role, other);
        }
    }

    private static int write(MapPicture picture, Path png, PrintStream out) {
        var img = picture.writePng(png);
        out.println("wrote " + png + " (" + img.getWidth() + " x " + img.getHeight() + " pixels, " + picture.scale() + " per cell)");
        return 0;
    }

    private static Rect area(Args args, String flag, GridMap map) {
        return RunCommand.area(args, flag, null, map);
    }
}
