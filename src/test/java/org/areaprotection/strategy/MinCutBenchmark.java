package org.areaprotection.strategy;

import java.nio.file.Path;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.SharedFiles;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;

/**
 * Not a test: a benchmark and sanity check to run by hand after {@code mvn test-compile}:
 * <pre>
 * java -cp target/classes:target/test-classes org.areaprotection.strategy.MinCutBenchmark [map.map]
 * </pre>
 * Part 1 times min-cut's allocation for 100 attackers on a 512 x 512 MovingAI map (default: the team's
 * darkforest.map), cold (a freshly loaded map, so no distance field is cached) and warm. Part 2 plays
 * a two-rooms map with a two-cell door, 100 attackers and 10 defenders, over ten seeds, for greedy,
 * min-cut and multi-stage.
 */
public final class MinCutBenchmark {
    private MinCutBenchmark() {
    }

    public static void main(String[] args) {
        Path file = args.length > 0 ? Path.of(args[0])
                : SharedFiles.movingAi("darkforest.map").orElseThrow(() -> new IllegalStateException("no shared darkforest.map; pass a map"));
        GridMap probe = GridMap.load(file);
        System.out.println("map " + probe);
        Rect whole = new Rect(0, 0, probe.width() - 1, probe.height() - 1);
        record Setup(String name, Placement placement) {
        }
        Setup[] setups = {
                new Setup("whole map", new Placement(whole, whole, whole)),
                new Setup("quadrants", new Placement(new Rect(0, 0, 255, 255), new Rect(0, 256, 255, 511), new Rect(256, 256, 511, 511))),
                new Setup("paper-size rects", new Placement(new Rect(70, 80, 89, 99), new Rect(70, 80, 89, 99), new Rect(120, 240, 139, 259))),
        };
        for (Setup setup : setups) {
            for (int defenders : new int[] {100, 50, 10}) {
                long worst = 0;
                long sum = 0;
                int seeds = 5;
                String last = "";
                for (long seed = 1; seed <= seeds; seed++) {
                    GridMap map = GridMap.load(file); // fresh: nothing cached
                    Instance inst = InstanceGenerator.generate(map, setup.placement(), 100, defenders, 150, seed);
                    DefenderView view = new DefenderView(map, inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
                    long t0 = System.nanoTime();
                    Allocation a = new MinCutStrategy(0).allocate(view, new SplittableRandom(seed));
                    long cold = System.nanoTime() - t0;
                    worst = Math.max(worst, cold);
                    sum += cold;
                    last = a.explanation().get(1);
                }
                System.out.printf("%-17s 100 attackers %3d defenders: cold allocation mean %.0f ms, worst %.0f ms  (seed %d: %s)%n",
                        setup.name(), defenders, sum / 1e6 / seeds, worst / 1e6, seeds, last);
            }
        }
        // warm: the same instance again on the same map object
        GridMap map = GridMap.load(file);
        Instance inst = InstanceGenerator.generate(map, setups[0].placement(), 100, 100, 150, 1);
        DefenderView view = new DefenderView(map, inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
        long best = Long.MAX_VALUE;
        for (int i = 0; i < 5; i++) {
            long t0 = System.nanoTime();
            new MinCutStrategy(0).allocate(view, new SplittableRandom(1));
            best = Math.min(best, System.nanoTime() - t0);
        }
        System.out.printf("whole map, 100/100, warm (fields cached): best of 5 %.0f ms%n", best / 1e6);

        twoRooms();
    }

    static void twoRooms() {
        String[] rows = new String[22];
        for (int y = 0; y < 22; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < 43; x++) {
                boolean wall = y == 0 || y == 21 || x == 0 || x == 42 || (x == 21 && y != 10 && y != 11);
                sb.append(wall ? '@' : '.');
            }
            rows[y] = sb.toString();
        }
        GridMap map = GridMap.fromRows("two rooms 43x22, door (21,10)-(21,11)", rows);
        System.out.println("map " + map);
        record Setup(String name, Rect attackers, Rect defenders) {
        }
        Setup[] setups = {
                new Setup("separated: attackers x 1-10, defenders x 14-20", new Rect(1, 1, 10, 20), new Rect(14, 1, 20, 20)),
                new Setup("overlap: both in x 1-20", new Rect(1, 1, 20, 20), new Rect(1, 1, 20, 20)),
        };
        Rect targets = new Rect(22, 1, 41, 20);
        for (Setup s : setups) {
            for (int defenders : new int[] {100, 50, 10}) {
                for (String strategy : new String[] {"greedy", "min-cut", "multi-stage"}) {
                    for (Params p : strategy.equals("min-cut")
                            ? new Params[] {Params.empty(), Params.empty().with("min-cut.raceMargin", "-10")}
                            : new Params[] {Params.empty()}) {
                        StringBuilder per = new StringBuilder();
                        int total = 0;
                        for (long seed = 1; seed <= 10; seed++) {
                            Instance inst = InstanceGenerator.generate(map, new Placement(s.attackers(), s.defenders(), targets),
                                    100, defenders, 150, seed);
                            RunResult r = new Simulation(inst, Strategies.create(strategy, p), seed).params(p).run();
                            total += r.arrived();
                            per.append(' ').append(r.arrived());
                        }
                        System.out.printf("%-48s 100:%-3d %-12s %-28s mean arrivals %5.1f  per seed:%s%n", s.name(), defenders,
                                strategy, p.asMap(), total / 10.0, per);
                    }
                }
            }
        }
    }
}
