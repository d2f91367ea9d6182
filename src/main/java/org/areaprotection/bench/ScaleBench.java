package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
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
import org.areaprotection.strategy.Observation;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.strategy.Strategy;

/**
 * The scale figure of issue 19: one run per strategy on an empty {@value #SIDE} x {@value #SIDE} map with
 * {@value #AGENTS} attackers and {@value #AGENTS} defenders drawn over the whole map (seed 1) and
 * {@value #STEPS} steps. Prints, per strategy, the wall and CPU time of the allocation, the wall time of
 * the simulation, the CPU time of the whole run (CPU times are the steadier figures on a shared machine:
 * the run is single-threaded)
 * and its peak heap; run it under {@code java -Xmx1g} to check that every strategy fits in 1 GB. One
 * round each: a run takes seconds to minutes.
 */
public final class ScaleBench {
    static final int SIDE = 2000;
    static final int AGENTS = 2000;
    static final int STEPS = 50;

    private ScaleBench() {
    }

    /** A strategy that measures the CPU time of its first allocation; everything else passes through. */
    private static final class CpuTimed implements Strategy {
        private final Strategy inner;
        private final ThreadMXBean threads;
        long allocationCpu = -1;

        CpuTimed(Strategy inner, ThreadMXBean threads) {
            this.inner = inner;
            this.threads = threads;
        }

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public Allocation allocate(DefenderView view, SplittableRandom rng) {
            long t0 = threads.getCurrentThreadCpuTime();
            Allocation a = inner.allocate(view, rng);
            if (allocationCpu < 0) {
                allocationCpu = threads.getCurrentThreadCpuTime() - t0;
            }
            return a;
        }

        @Override
        public int[] reallocate(Observation now) {
            return inner.reallocate(now);
        }

        @Override
        public boolean reallocates() {
            return inner.reallocates();
        }
    }

    /** The empty square map of the figure. */
    public static GridMap emptyMap(int side) {
        boolean[] open = new boolean[side * side];
        Arrays.fill(open, true);
        return new GridMap("empty-" + side + ".map", side, side, open);
    }

    /** Runs the figure for {@code strategies} (registered names) and prints a Markdown table to {@code out}. */
    public static void run(List<String> strategies, PrintStream out) {
        Objects.requireNonNull(strategies, "strategies");
        GridMap map = emptyMap(SIDE);
        Rect whole = new Rect(0, 0, SIDE - 1, SIDE - 1);
        Instance inst = InstanceGenerator.generate(map, new Placement(whole, whole, whole), AGENTS, AGENTS, STEPS, 1);
        out.printf(Locale.ROOT, "## scale (%d x %d empty map, %d + %d agents over the whole map, %d steps, seed 1; max heap %d MB)%n%n",
                SIDE, SIDE, AGENTS, AGENTS, STEPS, Runtime.getRuntime().maxMemory() >> 20);
        out.println("| strategy | allocation | allocation CPU | simulation | CPU of the run | " + HeapPeak.HEADER + " | result |");
        out.println("|---|---:|---:|---:|---:|---:|---|");
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        for (String s : strategies) {
            CpuTimed timed = new CpuTimed(Strategies.create(s, Params.empty()), threads);
            RunResult r;
            double cpu;
            String peak;
            try (HeapPeak heap = HeapPeak.start()) {
                long cpu0 = threads.getCurrentThreadCpuTime();
                r = new Simulation(inst, timed, 1).run(); // on this thread
                cpu = (threads.getCurrentThreadCpuTime() - cpu0) / 1e9;
                peak = heap.column();
            }
            out.printf(Locale.ROOT, "| %s | %.1f s | %.1f s | %.1f s | %.1f s | %s | %s |%n", s, r.allocationNanos() / 1e9,
                    timed.allocationCpu / 1e9, r.simulationNanos() / 1e9, cpu, peak, r.summaryLine());
            out.flush();
        }
        out.println();
    }
}
