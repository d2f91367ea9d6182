package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.OutputSet;
import org.areaprotection.grid.GridMap;
import org.areaprotection.render.RunScene;
import org.areaprotection.sim.PlanFile;

/**
 * {@code replay}: draws a saved plan file (docs/model.md, "Plan files") as {@code run} would have drawn the run:
 * animated GIF, PNG snapshot or terminal view. The plan is checked first (format, then the three rules);
 * the first problem is one line naming the plan's line, exit code 2.
 */
final class ReplayCommand implements Command {
    @Override
    public String name() {
        return "replay";
    }

    @Override
    public String summary() {
        return "draw a saved plan file as an animated GIF, a PNG or text";
    }

    @Override
    public String help() {
        return """
                usage: replay --plan FILE [--map FILE] (--gif OUT | --png OUT | --ascii) [--at STEP] ...

                Reads a plan file (docs/model.md, "Plan files"; as written by run --plan-out), checks
                that it is a valid run (starts and targets, one pair per agent in every line, lines in
                order, every phase within the rules) and draws it. For a plan written by run, the GIF is
                byte for byte the one run --gif draws with the same flags: the strategy's bottlenecks or
                cut cells, which a plan file has no place for, are read from FILE.groups beside the
                plan (run --plan-out writes it when there are any). The attackers'
                targets are the first 'attackers' entries of the goals line, the defenders' goals the rest.
                The last line on stdout is
                  replay arrived=K attackers=M defenders=N steps=T

                  --plan FILE            the plan file (required)
                  --map FILE             the MovingAI .map file the plan was made on (default: the plan's
                                         map_file, looked up as written, then by its file name, beside
                                         the plan, in the working directory, maps/ and maps/movingai/)
                """ + Watching.HELP;
    }

    /** The map a plan names, found as {@code --help} says; one line naming the plan when it is nowhere. */
    static Path planMap(Path planFile) {
        String named = PlanFile.mapFileOf(planFile);
        Path asWritten = Path.of(named);
        Path dir = planFile.toAbsolutePath().getParent();
        String fileName = asWritten.getFileName() == null ? named : asWritten.getFileName().toString();
        List<Path> candidates = List.of(dir.resolve(named), dir.resolve(fileName), Path.of(named), Path.of(fileName),
                Path.of("maps", fileName), Path.of("maps", "movingai", fileName));
        for (Path p : candidates) {
            if (Files.isRegularFile(p)) {
                return p;
            }
        }
        throw InputException.at(planFile.toString(), 1, 10, "map '" + named + "' not found beside the plan, in the working"
                + " directory, maps/ or maps/movingai/; give --map");
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = Watching.declare(new Args("replay").option("--map").option("--plan")).parse(argList);
        if (!args.positional().isEmpty()) {
            throw new InputException("unexpected argument '" + args.positional().get(0) + "' (see: replay --help)");
        }
        Path planFile = Path.of(args.require("--plan"));
        GridMap map = GridMap.load(args.has("--map") ? Path.of(args.get("--map", null)) : planMap(planFile));
        if (!Watching.wanted(args)) {
            throw new InputException("nothing to draw: give --gif FILE, --png FILE or --ascii (see: replay --help)");
        }
        PlanFile.Plan plan = PlanFile.read(planFile, map);
        Watching.check(args, map, plan.steps());
        RunScene scene = RunScene.of(map, plan, planFile.toString(), PlanFile.readGroups(planFile, map));
        if (!plan.mapFile().equals(map.name())) {
            err.println("note: the plan names map_file=" + plan.mapFile() + ", drawing it on " + map.name());
        }
        out.println("plan " + planFile + ": map " + map + ", " + plan.attackers() + " attackers, " + plan.defenders()
                + " defenders, " + plan.steps() + " steps");
        try (OutputSet outputs = new OutputSet()) { // the GIF and the PNG appear together or not at all
            Watching.write(args, scene, outputs, out);
            outputs.commit();
        }
        out.println("replay arrived=" + scene.arrivedBy(scene.steps()) + " attackers=" + plan.attackers() + " defenders="
                + plan.defenders() + " steps=" + plan.steps());
        return 0;
    }
}
