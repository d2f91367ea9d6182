package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.OutputSet;
import org.areaprotection.Parameter;
import org.areaprotection.RecordedName;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.render.RunScene;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Semantics;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.strategy.Strategy;

/** {@code run}: one instance, one strategy, one seed; prints the score and optionally writes the plan. */
final class RunCommand implements Command {
    @Override
    public String name() {
        return "run";
    }

    @Override
    public String summary() {
        return "play one instance with one strategy and print the score";
    }

    @Override
    public String help() {
        return """
                usage: run --map FILE [--attackers N] [--defenders N] [areas] [--strategy NAME] [--seed S] ...
                       run --instance FILE | --scen FILE [--defender-scen FILE] ... (see below)

                Draws an instance (starts and targets uniformly from the given rectangles, from the seed),
                lets the strategy allocate the defenders' goals, plays T steps of LRA* for both teams and
                prints the score. The last line on stdout is always
                  result arrived=K attackers=M defenders=N steps=T

                  --map FILE             MovingAI .map file (required unless --scenario, --instance or --scen)
                  --attackers N          number of attackers (default 100)
                  --defenders N          number of defenders (default 100)
                  --attacker-area x0,y0,x1,y1   where attackers start (default: whole map)
                  --defender-area x0,y0,x1,y1   where defenders start (default: the attacker area)
                  --target-area x0,y0,x1,y1     where the targets lie (default: whole map)
                                         corners inclusive, x = column, y = row, (0,0) top-left
                  --steps T              number of steps (default 150)
                  --seed S               seed of the instance, the strategy and the movers (default 1)
                  --strategy NAME        %s (default %s)
                  --attacker-strategy NAME   the attackers' strategy: %s (default %s; fixed is the
                                         attackers of the paper, the run is then the one-sided run)
                  --param KEY=VALUE      a parameter, repeatable (listed below); an unknown key or a bad
                                         value, even for a parameter the strategy does not read, is an error
                  --plan-out FILE        write the whole run as a plan file (docs/model.md §7), and the
                                         strategy's bottlenecks or cut cells as FILE.groups
                  --verbose              also print timings: allocation and the simulation itself
                  --explain              print how the strategy chose the defenders' goals (and, with
                                         --attacker-strategy, how the attackers re-planned)
                A run that takes more than 3 s reports its step on stderr every 5 s.

                or one cell of a scenario file (README, "Maps and scenarios") instead of --map, the counts,
                the areas and --steps; --seed defaults to the scenario's first seed, and its param lines
                apply under any --param:
                  run --scenario FILE [--map-name NAME] [--placement P] [--ratio D:A] [--seed S] ...
                """.formatted(String.join(", ", Strategies.names()), Strategies.defaultName(),
                        String.join(", ", AttackerStrategies.names()), AttackerStrategies.defaultName())
                + ScenarioFlags.help(false) + InstanceFlags.HELP + Watching.HELP + SemanticsFlag.HELP
                + "  under --semantics prototype the attackers are the paper's (fixed); another --attacker-strategy\n"
                + "  is refused with one line, exit code 2\n" + paramHelp();
    }

    /** The parameters' lines of --help, from their declarations. */
    static String paramHelp() {
        StringBuilder sb = new StringBuilder("\nparameters (--param KEY=VALUE; a scenario's param.KEY lines), by owner:\n");
        for (Parameter p : Strategies.runParameters()) {
            sb.append(String.format(java.util.Locale.ROOT, "  %-27s %s, default %s%n", p.key(), p.rangeText(), p.defaultText()));
            sb.append("      ").append(p.help()).append('\n');
        }
        return sb.toString();
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) {
        Args args = SemanticsFlag.declare(ScenarioFlags.declare(InstanceFlags.declare(Watching.declare(new Args("run")
                .option("--map").option("--attackers").option("--defenders")
                .option("--attacker-area").option("--defender-area").option("--target-area")
                .option("--steps").option("--seed").option("--strategy").option("--attacker-strategy").option("--param")
                .option("--plan-out").flag("--verbose").flag("--explain")))))
                .parse(argList);
        if (!args.positional().isEmpty()) {
            throw new InputException("unexpected argument '" + args.positional().get(0) + "' (see: run --help)");
        }
        ScenarioFlags.checkCombination(args, List.of("--map", "--attackers", "--defenders", "--attacker-area",
                "--defender-area", "--target-area", "--steps", "--instance", "--scen", "--defender-scen"));
        Params params = params(args);
        String strategyName = args.get("--strategy", Strategies.defaultName());
        Strategies.create(strategyName, params); // an unknown strategy or parameter fails before any work
        AttackerStrategies.create(args.get("--attacker-strategy", AttackerStrategies.defaultName()), params); // likewise
        // every file goes through one set: nothing appears unless the whole command succeeds
        try (OutputSet outputs = new OutputSet()) {
            return play(args, params, strategyName, outputs, out, err);
        }
    }

    private static int play(Args args, Params params, String strategyName, OutputSet outputs, PrintStream out, PrintStream err) {
        String attackerName = args.get("--attacker-strategy", AttackerStrategies.defaultName());
        GridMap map;
        long seed;
        Instance instance;
        InstanceFlags files = null;
        Path scenarioMap = null; // the scenario cell's map file, for --save-instance
        Semantics semantics = SemanticsFlag.of(args, Semantics.STANDARD);
        if (args.has(ScenarioFlags.SCENARIO)) {
            Scenario scenario = ScenarioFlags.scenario(args);
            semantics = SemanticsFlag.of(args, scenario.semantics());
            Cell cell = ScenarioFlags.cell(args, scenario);
            map = cell.map();
            seed = args.getLong("--seed", scenario.seeds()[0]);
            params = ScenarioFlags.params(scenario, params);
            out.println("cell " + cell);
            instance = cell.instance(seed);
            Path scenarioDir = Path.of(args.get(ScenarioFlags.SCENARIO, null)).toAbsolutePath().getParent();
            scenarioMap = scenarioDir.resolve(scenario.mapFile(cell.mapName())).normalize();
        } else {
            seed = args.getLong("--seed", 1);
            files = InstanceFlags.read(args, seed); // --instance, --scen
            map = files.map(args);
            if (files.instance() != null) {
                instance = files.instance();
            } else {
                int attackers = args.getInt("--attackers", 100, 0);
                int defenders = args.getInt("--defenders", 100, 0);
                int steps = args.getInt("--steps", 150, 0);
                Rect whole = new Rect(0, 0, map.width() - 1, map.height() - 1);
                Rect attackerArea = area(args, "--attacker-area", whole, map);
                Rect defenderArea = area(args, "--defender-area", attackerArea, map);
                Rect targetArea = area(args, "--target-area", whole, map);
                instance = InstanceGenerator.generate(map, new Placement(attackerArea, defenderArea, targetArea),
                        attackers, defenders, steps, seed);
            }
        }
        Strategy strategy = Strategies.create(strategyName, params);
        SemanticsFlag.check(semantics, List.of(strategyName), params);
        boolean watch = Watching.check(args, map, instance.steps());
        Path planOut = args.has("--plan-out") ? Path.of(args.get("--plan-out", null)) : null;
        if (planOut != null) {
            RecordedName.require(map.name(), planOut); // before the run, not after it
        }
        if (files != null) {
            files.save(args, instance, outputs);
        } else {
            InstanceFlags.save(args, instance, scenarioMap, outputs);
        }
        boolean record = planOut != null || watch;
        RunResult result = new Simulation(instance, strategy, seed).params(params).recording(record).semantics(semantics)
                .attackers(AttackerStrategies.create(attackerName, params))
                .afterEachStep(StepProgress.of(err, instance.steps())).run();
        if (planOut != null) {
            PlanFile.write(result, planOut, outputs);
            PlanFile.writeGroups(result, planOut, outputs); // bottlenecks and cuts, for replay's pictures
        }
        out.println("map " + map + ", strategy " + result.strategy() + ", seed " + seed
                + (semantics == Semantics.STANDARD ? "" : ", semantics " + semantics.key())
                + (attackerName.equals(AttackerStrategies.defaultName()) ? "" : ", attacker strategy " + attackerName));
        if (args.has("--explain")) {
            out.println("allocation:");
            for (String line : result.allocation().explanation()) {
                out.println("  " + line);
            }
            if (args.has("--attacker-strategy")) {
                out.println("attackers:");
                for (String line : result.attackerExplanation()) {
                    out.println("  " + line);
                }
            }
        }
        if (args.has("--verbose")) {
            out.printf("time allocation=%.3f ms simulation=%.3f ms%n", result.allocationNanos() / 1e6, result.simulationNanos() / 1e6);
            out.println("objectives distance-sum=" + result.finalDistanceSum() + " captured-steps=" + result.capturedSteps());
            out.println("search a*-searches=" + result.searches() + " expansions=" + result.expansions());
        }
        if (watch) {
            Watching.write(args, RunScene.of(result), outputs, out);
        }
        outputs.commit();
        out.println(result.summaryLine());
        return 0;
    }

    static Params params(Args args) {
        Params p = Params.empty();
        for (String kv : args.all("--param")) {
            p = p.with(kv);
        }
        p.check(Strategies.runParameters());
        return p;
    }

    /** The rectangle given by {@code flag}, checked to lie on the map, or {@code def} when the flag is absent. */
    static Rect area(Args args, String flag, Rect def, GridMap map) {
        String v = args.get(flag, null);
        if (v == null) {
            return def;
        }
        Rect r = Rect.parse(v, flag);
        if (!r.fits(map)) {
            throw new InputException(flag + " " + v + " is off the map (" + map.width() + " x " + map.height()
                    + ": x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        return r;
    }
}
