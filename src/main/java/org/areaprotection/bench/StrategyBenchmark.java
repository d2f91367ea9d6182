package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Allocation;
import org.areaprotection.strategy.DefenderView;
import org.areaprotection.strategy.Strategies;

/**
 * Two {@code bench} parts about strategies rather than the mover, printed as Markdown:
 * <ul>
 * <li><b>allocation</b>: the time of one strategy's allocation for 100 attackers and 100, 50 and 10
 *     defenders on a 512 x 512 map in three placements (whole map, quadrants, the paper-size rectangles), on
 *     a freshly loaded map (cold: no distance field cached, as in a first run) and again on the same view
 *     (warm), wall and thread CPU time; the allocation must be the same both times.</li>
 * <li><b>two-rooms</b>: arrivals of greedy, min-cut (also with a race margin of -10) and multi-stage on two
 *     rooms joined by a two-cell door, 100 attackers, 10 seeds; not a timing, the figure the README quotes.</li>
 * </ul>
 */
public final class StrategyBenchmark {
    private final PrintStream out;

    public StrategyBenchmark(PrintStream out) {
        this.out = Objects.requireNonNull(out, "out");
    }

    /**
     * The allocation part. O(seeds x placements x 3) allocations, each on a freshly loaded map.
     *
     * @param mapFile  a map at least 512 x 512 (the placements are fixed rectangles on it)
     * @param strategy a registry name, with {@code params} its parameters (checked by the registry)
     * @param seeds    seeds 1..seeds per row, at least 1
     */
    public void allocation(Path mapFile, String strategy, Params params, int seeds) {
        if (seeds < 1) {
            throw new IllegalArgumentException("seeds must be at least 1, got " + seeds);
        }
        Strategies.create(strategy, params); // an unknown name or parameter fails before any work
        GridMap probe = GridMap.load(mapFile);
        if (probe.width() < 512 || probe.height() < 512) {
            throw new IllegalArgumentException("the allocation part needs a map of at least 512 x 512, got " + probe);
        }
        Rect whole = new Rect(0, 0, probe.width() - 1, probe.height() - 1);
        List<Object[]> setups = List.of(
                new Object[] {"whole map", new Placement(whole, whole, whole)},
                new Object[] {"quadrants", new Placement(new Rect(0, 0, 255, 255), new Rect(0, 256, 255, 511), new Rect(256, 256, 511, 511))},
                new Object[] {"paper-size rectangles", new Placement(new Rect(70, 80, 89, 99), new Rect(70, 80, 89, 99),
                        new Rect(120, 240, 139, 259))});
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        out.printf(Locale.ROOT, "## Allocation: %s on %s (100 attackers, seeds 1..%d; the first pays the JIT)%n%n", strategy, probe, seeds);
        out.println("| placement | defenders | cold mean | cold worst | cold cpu mean | warm mean | groups (seed 1) |");
        out.println("|---|---:|---:|---:|---:|---:|---:|");
        for (Object[] setup : setups) {
            for (int defenders : new int[] {100, 50, 10}) {
                double coldSum = 0;
                double coldWorst = 0;
                double cpuSum = 0;
                double warmSum = 0;
                int groups = 0;
                for (long seed = 1; seed <= seeds; seed++) {
                    GridMap map = GridMap.load(mapFile); // fresh: nothing cached
                    Instance inst = InstanceGenerator.generate(map, (Placement) setup[1], 100, defenders, 150, seed);
                    DefenderView view = new DefenderView(map, inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
                    long t0 = System.nanoTime();
                    long c0 = cpu.getCurrentThreadCpuTime();
                    Allocation cold = Strategies.create(strategy, params).allocate(view, new SplittableRandom(seed));
                    long t1 = System.nanoTime();
                    long c1 = cpu.getCurrentThreadCpuTime();
                    Allocation warm = Strategies.create(strategy, params).allocate(view, new SplittableRandom(seed));
                    long t2 = System.nanoTime();
                    if (!Arrays.equals(cold.goals(), warm.goals())) {
                        throw new IllegalStateException(strategy + " seed " + seed + ": the allocation is not reproducible");
                    }
                    coldSum += (t1 - t0) / 1e6;
                    coldWorst = Math.max(coldWorst, (t1 - t0) / 1e6);
                    cpuSum += (c1 - c0) / 1e6;
                    warmSum += (t2 - t1) / 1e6;
                    groups = seed == 1 ? cold.groups().size() : groups;
                }
                out.printf(Locale.ROOT, "| %s | %d | %.1f ms | %.1f ms | %.1f ms | %.1f ms | %d |%n", setup[0], defenders,
                        coldSum / seeds, coldWorst, cpuSum / seeds, warmSum / seeds, groups);
            }
        }
        out.println();
    }

    /** The two-rooms part: 2 placements x 3 team sizes x 4 settings x 10 seeds, 240 runs of 150 steps. */
    public void twoRooms() {
        String[] rows = new String[22];
        for (int y = 0; y < 22; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < 43; x++) {
                boolean wall = y == 0 || y == 21 || x == 0 || x == 42 || (x == 21 && y != 10 && y != 11);
                sb.append(wall ? '@' : '.');
            }
            rows[y] = sb.toString();
        }
        GridMap map = GridMap.fromRows("two-rooms-43x22", rows);
        Rect targets = new Rect(22, 1, 41, 20);
        List<Object[]> setups = List.of(
                new Object[] {"separated: attackers x 1-10, defenders x 14-20", new Rect(1, 1, 10, 20), new Rect(14, 1, 20, 20)},
                new Object[] {"overlap: both in x 1-20", new Rect(1, 1, 20, 20), new Rect(1, 1, 20, 20)});
        out.println("## Two rooms: arrivals of 100 attackers (43 x 22, door (21,10)-(21,11), targets x 22-41, seeds 1..10)");
        out.println();
        out.println("| placement | defenders | strategy | parameters | mean arrivals | per seed |");
        out.println("|---|---:|---|---|---:|---|");
        for (Object[] s : setups) {
            Placement placement = new Placement((Rect) s[1], (Rect) s[2], targets);
            for (int defenders : new int[] {100, 50, 10}) {
                for (String strategy : List.of("greedy", "min-cut", "multi-stage")) {
                    List<Params> settings = strategy.equals("min-cut")
                            ? List.of(Params.empty(), Params.empty().with("min-cut.raceMargin", "-10")) : List.of(Params.empty());
                    for (Params p : settings) {
                        StringBuilder per = new StringBuilder();
                        int total = 0;
                        for (long seed = 1; seed <= 10; seed++) {
                            Instance inst = InstanceGenerator.generate(map, placement, 100, defenders, 150, seed);
                            RunResult r = new Simulation(inst, Strategies.create(strategy, p), seed).params(p).run();
                            total += r.arrived();
                            per.append(seed > 1 ? " " : "").append(r.arrived());
                        }
                        out.printf(Locale.ROOT, "| %s | %d | %s | %s | %.1f | %s |%n", s[0], defenders, strategy,
                                p.asMap().isEmpty() ? "defaults" : p.asMap(), total / 10.0, per);
                    }
                }
            }
        }
        out.println();
    }
}
