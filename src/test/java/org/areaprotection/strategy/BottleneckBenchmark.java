package org.areaprotection.strategy;

import java.nio.file.Path;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;

/**
 * Benchmark, not a test: times one allocation of a strategy on a map for a few seeds, once on a freshly
 * loaded map (its distance-field cache empty, as in a first run) and once more on the same view. Prints
 * wall and thread CPU time (the latter is steadier on a shared machine). Seed 1 also pays the JIT.
 *
 * <pre>
 * mvn -q -B test-compile
 * java -cp target/classes:target/test-classes org.areaprotection.strategy.BottleneckBenchmark \
 *     ../shared/maps/movingai/darkforest.map 100 10 bottleneck [seeds] [key=value ...]
 * </pre>
 */
public final class BottleneckBenchmark {
    private BottleneckBenchmark() {
    }

    public static void main(String[] args) {
        Path file = Path.of(args[0]);
        int attackers = Integer.parseInt(args[1]);
        int defenders = Integer.parseInt(args[2]);
        String name = args.length > 3 ? args[3] : "bottleneck";
        int seeds = args.length > 4 ? Integer.parseInt(args[4]) : 5;
        Params params = Params.empty();
        for (int i = 5; i < args.length; i++) {
            params = params.with(args[i]);
        }
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        for (int seed = 1; seed <= seeds; seed++) {
            GridMap map = GridMap.load(file);
            Rect whole = new Rect(0, 0, map.width() - 1, map.height() - 1);
            Instance inst = InstanceGenerator.generate(map, new Placement(whole, whole, whole), attackers, defenders, 150, seed);
            DefenderView view = new DefenderView(map, inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
            long t0 = System.nanoTime();
            long c0 = cpu.getCurrentThreadCpuTime();
            Allocation cold = Strategies.create(name, params).allocate(view, new SplittableRandom(seed));
            long t1 = System.nanoTime();
            long c1 = cpu.getCurrentThreadCpuTime();
            Allocation warm = Strategies.create(name, params).allocate(view, new SplittableRandom(seed));
            long t2 = System.nanoTime();
            long c2 = cpu.getCurrentThreadCpuTime();
            if (!java.util.Arrays.equals(cold.goals(), warm.goals())) {
                throw new IllegalStateException("allocation is not reproducible");
            }
            System.out.printf("%s seed %d: %d attackers, %d defenders: cold %.1f ms (cpu %.1f), warm %.1f ms (cpu %.1f), %d bottlenecks%n",
                    name, seed, attackers, defenders, (t1 - t0) / 1e6, (c1 - c0) / 1e6, (t2 - t1) / 1e6, (c2 - c1) / 1e6,
                    cold.groups().size());
        }
    }
}
