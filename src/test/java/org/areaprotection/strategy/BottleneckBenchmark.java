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
 * Benchmark, not a test: times one allocation per strategy on a map, for a few seeds, with the map's
 * distance-field cache cold (a freshly loaded map per seed, as in a first run) and then warm.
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
        for (int seed = 1; seed <= seeds; seed++) {
            GridMap map = GridMap.load(file);
            Rect whole = new Rect(0, 0, map.width() - 1, map.height() - 1);
            Instance inst = InstanceGenerator.generate(map, new Placement(whole, whole, whole), attackers, defenders, 150, seed);
            DefenderView view = new DefenderView(map, inst.defenderStarts(), inst.attackerStarts(), inst.attackerTargets());
            long t0 = System.nanoTime();
            Allocation cold = Strategies.create(name, params).allocate(view, new SplittableRandom(seed));
            long t1 = System.nanoTime();
            Allocation warm = Strategies.create(name, params).allocate(view, new SplittableRandom(seed));
            long t2 = System.nanoTime();
            if (!java.util.Arrays.equals(cold.goals(), warm.goals())) {
                throw new IllegalStateException("allocation is not reproducible");
            }
            System.out.printf("%s seed %d: %d attackers, %d defenders: cold %.1f ms, warm %.1f ms, %d bottlenecks, %d explanation lines%n",
                    name, seed, attackers, defenders, (t1 - t0) / 1e6, (t2 - t1) / 1e6, cold.groups().size(), cold.explanation().size());
        }
    }
}
