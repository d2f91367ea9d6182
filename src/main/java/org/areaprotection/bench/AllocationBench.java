package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.util.List;
import java.util.Locale;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

/** The {@code alloc} part of {@link Benchmark}: bytes allocated per paper-size run, per strategy. */
final class AllocationBench {
    private final GridMap map;
    private final Placement overlap;
    private final Placement separated;
    private final PrintStream out;

    AllocationBench(GridMap map, Placement overlap, Placement separated, PrintStream out) {
        this.map = map;
        this.overlap = overlap;
        this.separated = separated;
        this.out = out;
    }

    /**
     * Prints the bytes one 150-step run of 100 attackers and 100 defenders allocates on the map, per
     * placement and strategy, read from the thread allocation counter around {@link Simulation#run}. A
     * warm-up run first fills the map's caches, so the figure is what a run adds, not the fields.
     */
    void run() {
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        out.println("## alloc (100 attackers, 100 defenders, 150 steps, after a warm-up run)");
        out.println();
        out.println("| placement | strategy | allocated per run |");
        out.println("|---|---|---:|");
        long thread = Thread.currentThread().getId();
        for (String placement : List.of("overlap", "separated")) {
            Instance inst = InstanceGenerator.generate(map, placement.equals("overlap") ? overlap : separated, 100, 100, 150, 1000);
            for (String strategy : Strategies.names()) {
                new Simulation(inst, Strategies.create(strategy, Params.empty()), 1).run();
                long before = bean.getThreadAllocatedBytes(thread);
                new Simulation(inst, Strategies.create(strategy, Params.empty()), 1).run();
                long bytes = bean.getThreadAllocatedBytes(thread) - before;
                out.printf(Locale.ROOT, "| %s | %s | %.1f MB |%n", placement, strategy, bytes / 1e6);
            }
        }
        out.println();
    }
}
