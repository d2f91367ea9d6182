package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.Echo;
import org.areaprotection.InputException;
import org.areaprotection.bench.Benchmark;
import org.areaprotection.bench.PaperMatrixBench;
import org.areaprotection.bench.PrototypeBenchmark;
import org.areaprotection.bench.ScaleBench;
import org.areaprotection.bench.StrategyBenchmark;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Placement;
import org.areaprotection.strategy.Strategies;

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
                usage: bench [--quick] [--only run|mover|memory] [--map FILE]
                       bench --only allocation [--strategy NAME] [--param KEY=VALUE] [--seeds K] [--map FILE]
                       bench --only two-rooms
                       bench --only prototype [--quick] [--map FILE] [--crosscheck DIR]
                       java -Xmx1g -jar ... bench --only scale [--strategy A,B]
                       bench [--quick] --only attack [--map FILE] [--param KEY=VALUE]
                       bench --only paper-matrix [--seeds K] [--scenario FILE]

                Prints Markdown: the floor (one BFS distance field times the distinct goals of a run), one
                paper-size run per placement and strategy on the whole 512 x 512 dark forest split into
                allocation and simulation with its ratio to the floor, the mover's cost per agent-step at
                200, 2,000 and 20,000 agents on a generated 1024 x 1024 map (10% random obstacles) with the
                heap it takes (peak in use, most kept after a collection), and the bytes one paper-size run
                allocates per strategy (thread allocation counter).
                Warm-up rounds first, then timed rounds; median and min-max.

                  --quick      fewer rounds; leaves out the lazy-exact tiles and the one crowd of 20,000
                               (under a minute)
                  --only PART  only the floor and run figures (run), only the mover figures (mover), only
                               the bytes one paper-size run allocates per strategy (memory);
                               or one of the parts that bench without --only leaves out:
                               allocation: one strategy's allocation time, cold and warm, for 100
                               attackers and 100, 50, 10 defenders in three placements on a 512 x 512 map
                               two-rooms: arrivals of greedy, min-cut and multi-stage on two rooms with a
                               two-cell door, 10 seeds (about 10 s)
                               scale: one run per strategy (--strategy A,B: these) on an empty 2000 x 2000
                               map with 2,000 attackers, 2,000 defenders and 50 steps: allocation time, CPU
                               time and heap (peak in use / kept); run it under java -Xmx1g to check that each fits in 1 GB
                               (minutes)
                               prototype: --semantics prototype: every run of the cross-check set beside
                               the prototype's own seconds, and RND, GRD and SIM with 100 + 100 agents for
                               150 steps on the map
                               attack: one reassign re-matching of 100 attackers on a 100 x 100 map, and
                               two-sided against one-sided runs per defence on maps/waterfront.map (the
                               paper's separated cell, 1:2); --param sets the attacker strategies'
                               parameters (e.g. reassign.every=10 reassign.blockedCount=1, the old rule)
                               paper-matrix: the paper's matrix on one thread, seeds 1..K of every
                               cell (default 2; 10 is the whole matrix), after a warm-up pass of seed 1:
                               per strategy thread CPU and wall time per run, its ratio to greedy's,
                               expansions per agent-step, searches, failed searches, reallocations
                  --scenario FILE  for paper-matrix: the scenario (default scenarios/paper.scenario)
                  --crosscheck DIR  the cross-check folder for --only prototype (default scenarios/crosscheck)
                  --map FILE   the map (default maps/movingai/darkforest.map)
                  --strategy NAME, --param KEY=VALUE, --seeds K
                               for allocation: the strategy (default min-cut), its parameters
                               (repeatable), seeds 1..K per row (default 5; paper-matrix: 2)
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = new Args("bench").flag("--quick").option("--only").option("--map")
                .option("--strategy").option("--param").option("--seeds").option("--crosscheck").option("--scenario").parse(argList);
        String only = args.get("--only", "all");
        if (!List.of("all", "run", "mover", "memory", "allocation", "two-rooms", "scale", "prototype", "attack", "paper-matrix")
                .contains(only)) {
            throw new InputException("--only: expected run, mover, memory, allocation, two-rooms, scale, prototype, attack or"
                    + " paper-matrix, got "
                    + Echo.quote(only));
        }
        if (args.has("--crosscheck") && !only.equals("prototype")) {
            throw new InputException("--crosscheck goes with --only prototype");
        }
        if (args.has("--scenario") && !only.equals("paper-matrix")) {
            throw new InputException("--scenario goes with --only paper-matrix");
        }
        if (!only.equals("allocation")) {
            for (String f : List.of("--strategy", "--param", "--seeds")) {
                if (args.has(f) && !(only.equals("scale") && f.equals("--strategy")) && !(only.equals("paper-matrix") && f.equals("--seeds"))
                        && !(only.equals("attack") && f.equals("--param"))) {
                    throw new InputException(f + " goes with --only allocation" + (f.equals("--strategy") ? " or --only scale"
                            : f.equals("--seeds") ? " or --only paper-matrix" : " or --only attack"));
                }
            }
        }
        if (only.equals("paper-matrix")) {
            Path scenario = Path.of(args.get("--scenario", "scenarios/paper.scenario"));
            if (!Files.exists(scenario)) {
                throw new InputException((args.has("--scenario") ? "--scenario " : "") + scenario
                        + ": no such file" + (args.has("--scenario") ? "" : " (run from the repository's root, or give --scenario)"));
            }
            new PaperMatrixBench(out).run(Scenario.load(scenario), args.getInt("--seeds", 2, 1));
            return 0;
        }
        if (only.equals("scale")) {
            List<String> names = args.has("--strategy") ? ExperimentCommand.strategyList(args.get("--strategy", "")) : Strategies.names();
            for (String s : names) {
                Strategies.create(s, org.areaprotection.Params.empty()); // an unknown name fails before any run
            }
            ScaleBench.run(names, out);
            return 0;
        }
        if (only.equals("attack")) {
            Path water = Path.of(args.get("--map", "maps/waterfront.map"));
            if (!Files.exists(water)) {
                throw new InputException(water + ": no such file (give --map)");
            }
            boolean quick = args.has("--quick");
            org.areaprotection.Params params = RunCommand.params(args);
            org.areaprotection.attack.AttackerStrategies.create("reassign", params); // a bad key or value fails before any run
            new org.areaprotection.bench.AttackBench(quick ? 1 : 3, quick ? 3 : 7, out, params).run(GridMap.load(water),
                    new Placement(new Rect(25, 70, 44, 89), new Rect(50, 30, 69, 49), new Rect(20, 1, 39, 20)));
            return 0;
        }
        Path mapFile = Path.of(args.get("--map", "maps/movingai/darkforest.map"));
        if (!Files.exists(mapFile) && !args.has("--map")) {
            throw new InputException(mapFile + ": no such file (run from the repository's root, or give --map)");
        }
        if (only.equals("two-rooms")) {
            new StrategyBenchmark(out).twoRooms();
            return 0;
        }
        if (only.equals("allocation")) {
            GridMap probe = GridMap.load(mapFile);
            if (probe.width() < 512 || probe.height() < 512) {
                throw new InputException("--map " + mapFile + ": the allocation part needs a map of at least 512 x 512, got "
                        + probe.width() + " x " + probe.height());
            }
            new StrategyBenchmark(out).allocation(mapFile, args.get("--strategy", "min-cut"), RunCommand.params(args),
                    args.getInt("--seeds", 5, 1));
            return 0;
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
        if (only.equals("prototype")) {
            PrototypeBenchmark b = new PrototypeBenchmark(1, quick ? 1 : 3, out);
            out.println("# area-protection bench --only prototype");
            out.println();
            b.crossCheck(Path.of(args.get("--crosscheck", CrossCheckCommand.DEFAULT_DIR)));
            b.largeRun(map, overlap, separated);
            return 0;
        }
        Benchmark bench = new Benchmark(map, overlap, separated, quick ? 1 : 3, quick ? 3 : 7, new int[] {200, 2_000, 20_000}, 150,
                quick, out);
        if (only.equals("memory")) {
            bench.header();
            bench.memory();
            return 0;
        }
        bench.run(!only.equals("mover"), only.equals("all") || only.equals("mover"));
        if (only.equals("all")) {
            bench.memory();
        }
        return 0;
    }
}
