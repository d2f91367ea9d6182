package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.instance.PrototypeFile;
import org.areaprotection.prototype.CrossCheckRuns;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Semantics;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

/**
 * The speed of {@code --semantics prototype}: every run of a cross-check folder beside the prototype's
 * own seconds, and a paper-size run (100 + 100 agents, 150 steps) of RND, GRD and SIM on a large map.
 * Warm-up rounds first, then timed rounds; wall time with {@link System#nanoTime} and the thread's CPU
 * time (the machine may be shared), medians with min-max.
 */
public final class PrototypeBenchmark {
    private static final List<String> STRATEGIES = List.of("random", "greedy", "bottleneck");
    private final ThreadMXBean threads = ManagementFactory.getThreadMXBean();
    private final int warmup;
    private final int rounds;
    private final PrintStream out;

    public PrototypeBenchmark(int warmup, int rounds, PrintStream out) {
        if (warmup < 0 || rounds < 1) {
            throw new IllegalArgumentException("need warmup >= 0 and rounds >= 1, got " + warmup + ", " + rounds);
        }
        this.warmup = warmup;
        this.rounds = rounds;
        this.out = out;
    }

    /** Wall and CPU time of one run, ms. */
    private record Sample(RunResult result, double wall, double cpu) {
    }

    private Sample once(Instance instance, String strategy) {
        long c0 = threads.getCurrentThreadCpuTime();
        long t0 = System.nanoTime();
        RunResult r = new Simulation(instance, Strategies.create(strategy, Params.empty()), 1).semantics(Semantics.PROTOTYPE).run();
        return new Sample(r, (System.nanoTime() - t0) / 1e6, (threads.getCurrentThreadCpuTime() - c0) / 1e6);
    }

    /** Median wall and CPU times over the timed rounds, and the last result. */
    private Object[] timed(Instance instance, String strategy) {
        for (int i = 0; i < warmup; i++) {
            once(instance, strategy);
        }
        double[] wall = new double[rounds];
        double[] cpu = new double[rounds];
        Sample s = null;
        for (int i = 0; i < rounds; i++) {
            s = once(instance, strategy);
            wall[i] = s.wall();
            cpu[i] = s.cpu();
        }
        return new Object[] {Benchmark.Timing.of(wall), Benchmark.Timing.of(cpu), s.result()};
    }

    /** The cross-check folder's runs: ours under prototype semantics beside the prototype's seconds. */
    public void crossCheck(Path dir) {
        out.println("## prototype semantics: the cross-check set (" + dir + ")");
        out.println();
        out.println("| instance | strategy | ours wall | ours CPU | prototype |");
        out.println("|---|---|---:|---:|---:|");
        double ours = 0;
        double oursCpu = 0;
        double theirs = 0;
        for (CrossCheckRuns.Row row : CrossCheckRuns.read(dir.resolve("prototype-runs.csv"))) {
            Instance instance = PrototypeFile.load(dir.resolve("instances").resolve(row.instance() + ".txt"));
            Object[] t = timed(instance, row.registryName());
            Benchmark.Timing wall = (Benchmark.Timing) t[0];
            Benchmark.Timing cpu = (Benchmark.Timing) t[1];
            ours += wall.median();
            oursCpu += cpu.median();
            if (!Double.isNaN(row.seconds())) {
                theirs += row.seconds();
            }
            out.printf(Locale.ROOT, "| %s | %s | %s | %.1f ms | %s |%n", row.instance(), row.strategy(), wall, cpu.median(),
                    row.failure() != null ? "crashed" : String.format(Locale.ROOT, "%.1f s", row.seconds()));
        }
        out.printf(Locale.ROOT, "%nwhole set: ours %.2f s wall (%.2f s CPU), the prototype %.1f s (runs that completed)%n%n",
                ours / 1e3, oursCpu / 1e3, theirs);
    }

    /** RND, GRD and SIM on the map, 100 + 100 agents and 150 steps, per placement. */
    public void largeRun(GridMap map, Placement overlap, Placement separated) {
        out.println("## prototype semantics: 100 attackers, 100 defenders, 150 steps on " + map);
        out.println();
        out.println("| placement | strategy | wall | CPU | allocation (last round) | A* searches | expansions | arrived |");
        out.println("|---|---|---:|---:|---:|---:|---:|---:|");
        for (String name : List.of("overlap", "separated")) {
            Instance instance = InstanceGenerator.generate(map, name.equals("overlap") ? overlap : separated, 100, 100, 150, 1);
            for (String strategy : STRATEGIES) {
                Object[] t = timed(instance, strategy);
                RunResult r = (RunResult) t[2];
                out.printf(Locale.ROOT, "| %s | %s | %s | %.0f ms | %.1f ms | %d | %d | %d |%n", name, strategy, t[0],
                        ((Benchmark.Timing) t[1]).median(), r.allocationNanos() / 1e6, r.searches(), r.expansions(), r.arrived());
            }
        }
        out.println();
    }
}
