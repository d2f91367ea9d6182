package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.bench.Benchmark;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Placement;

/** {@code bench}: the speed figures (floor, run, mover, memory) as a Markdown report. */
final class BenchCommand implements Command {
    @Override
    public String name() {
        return "bench";
    }

    @Override
    public String summary() {
        return "measure speed: BFS floor, paper-size runs, mover cost per agent-step, memory";
    }

    @Override
    public String help() {
        return """
                usage: bench [--quick] [--only run|mover|attack] [--map FILE]

                Prints Markdown: the floor (one BFS distance field times the distinct goals of a run), one
                paper-size run per placement and strategy on the whole 512 x 512 dark forest split into
                allocation and simulation with its ratio to the floor, the mover's cost per agent-step at
                200, 2,000 and 20,000 agents on a generated 1024 x 1024 map (10% random obstacles), and the
                peak heap.
                Warm-up rounds first, then timed rounds; median and min-max.

                  --quick      fewer rounds; leaves out the lazy-exact tiles and the one crowd of 20,000
                               (under a minute)
                  --only PART  only the floor and run figures (run), only the mover figures (mover), or
                               only the attackers' strategies (attack: one reassign re-matching of 100
                               attackers on a 100 x 100 map, and two-sided against one-sided runs on
                               maps/waterfront.map, the paper's separated cell)
                  --map FILE   the map (default maps/movingai/darkforest.map)
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("bench").flag("--quick").option("--only").option("--map").parse(argList);
        String only = args.get("--only", "all");
        if (!List.of("all", "run", "mover", "attack").contains(only)) {
            throw new InputException("--only: expected run, mover or attack, got " + only);
        }
        if (only.equals("attack")) {
            Path water = Path.of(args.get("--map", "maps/waterfront.map"));
            if (!Files.exists(water)) {
                throw new InputException(water + ": no such file (give --map)");
            }
            boolean quick = args.has("--quick");
            new org.areaprotection.bench.AttackBench(quick ? 1 : 3, quick ? 3 : 7, out).run(GridMap.load(water),
                    new Placement(new Rect(25, 70, 44, 89), new Rect(50, 30, 69, 49), new Rect(20, 1, 39, 20)));
            return 0;
        }
        Path mapFile = Path.of(args.get("--map", "maps/movingai/darkforest.map"));
        if (!Files.exists(mapFile) && !args.has("--map")) {
            Path shared = Path.of("../shared/maps/movingai/darkforest.map");
            if (Files.exists(shared)) {
                mapFile = shared;
            } else {
                throw new InputException(mapFile + ": no such file (give --map)");
            }
        }
        GridMap map = GridMap.load(mapFile);
        Placement overlap;
        Placement separated;
        if (map.width() == 512 && map.height() == 512) {
            // the whole dark forest: teams about 210 cells (shortest path) from the targets
            Rect teams = new Rect(70, 80, 89, 99);
            Rect targets = new Rect(120, 240, 139, 259);
            overlap = new Placement(teams, teams, targets);
            separated = new Placement(teams, new Rect(150, 180, 169, 199), targets);
        } else {
            int w = map.width();
            int h = map.height();
            Rect teams = new Rect(0, 0, w / 3, h / 3);
            Rect targets = new Rect(w - 1 - w / 3, h - 1 - h / 3, w - 1, h - 1);
            overlap = new Placement(teams, teams, targets);
            separated = new Placement(teams, new Rect(w - 1 - w / 3, 0, w - 1, h / 3), targets);
        }
        boolean quick = args.has("--quick");
        new Benchmark(map, overlap, separated, quick ? 1 : 3, quick ? 3 : 7, new int[] {200, 2_000, 20_000}, 150, quick, out)
                .run(!only.equals("mover"), !only.equals("run"));
        return 0;
    }
}
