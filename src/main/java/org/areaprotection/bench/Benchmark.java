package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.areaprotection.Params;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.move.MoverParameters;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Allocation;
import org.areaprotection.strategy.DefenderView;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.strategy.Strategy;

/**
 * The speed figures of the simulator, measured with the JDK alone: warm-up rounds, then timed rounds
 * with {@link System#nanoTime}, reported as median and min-max.
 *
 * <ul>
 * <li><b>floor</b>: one BFS distance field on the map, times the distinct goals of a run: the work any
 *     mover with an exact heuristic must do once;
 * <li><b>run</b>: a paper-size run (100 + 100 agents, 150 steps) on the whole map per placement and
 *     strategy, on a fresh copy of the map each round so that its fields are computed inside the run,
 *     split into allocation and simulation, and its ratio to the floor;
 * <li><b>mover</b>: simulation cost per agent-step on a large generated map at growing crowd sizes,
 *     distance fields cached by a warm-up run; wall time, the thread's CPU time (median), and the least
 *     CPU time of the timed rounds, the steadiest figure on a shared machine; and the heap over each
 *     size's rounds ({@link HeapPeak}: its peak in use, and the most kept after a collection);
 * <li><b>alloc</b>: bytes one paper-size run allocates per strategy (the thread allocation counter),
 *     after a warm-up run on the same map, so distance fields and pooled scratch arrays are already made.
 * </ul>
 */
public final class Benchmark {
    /** Median and range of repeated timings, in milliseconds. */
    public record Timing(double median, double min, double max) {
        static Timing of(double[] ms) {
            double[] s = ms.clone();
            Arrays.sort(s);
            double median = s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
            return new Timing(median, s[0], s[s.length - 1]);
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%.2f ms (%.2f-%.2f)", median, min, max);
        }
    }

    private final GridMap map;
    private final Placement overlap;
    private final Placement separated;
    private final int warmup;
    private final int rounds;
    private final int[] crowdSizes;
    private final int moverSteps;
    private final boolean quick;
    private final PrintStream out;

    /**
     * @param map        the map of the floor and run figures (the whole 512 x 512 dark forest)
     * @param crowdSizes total agents (attackers + defenders) of the mover figures
     * @param quick      whether to leave out the slowest mover figures (lazy exact tiles, one crowd of 20,000)
     */
    public Benchmark(GridMap map, Placement overlap, Placement separated, int warmup, int rounds, int[] crowdSizes, int moverSteps,
            boolean quick, PrintStream out) {
        this.map = Objects.requireNonNull(map, "map");
        this.overlap = Objects.requireNonNull(overlap, "overlap");
        this.separated = Objects.requireNonNull(separated, "separated");
        if (warmup < 0 || rounds < 1) {
            throw new IllegalArgumentException("need warmup >= 0 and rounds >= 1");
        }
        this.warmup = warmup;
        this.rounds = rounds;
        this.crowdSizes = crowdSizes.clone();
        this.moverSteps = moverSteps;
        this.quick = quick;
        this.out = Objects.requireNonNull(out, "out");
    }

    /** Prints the floor and run figures when {@code runs}, the mover and memory figures when {@code mover}. */
    public void run(boolean runs, boolean mover) {
        header();
        if (!runs) {
            mover();
            return;
        }
        Timing bfs = floorField();
        out.println("## floor");
        out.println();
        out.println("one BFS distance field on " + map + ": " + bfs);
        out.println();
        out.println("## run (100 attackers, 100 defenders, 150 steps)");
        out.println();
        out.println("| placement | strategy | allocation | simulation | distinct goals | floor | run / floor |");
        out.println("|---|---|---:|---:|---:|---:|---:|");
        for (String placement : List.of("overlap", "separated")) {
            for (String strategy : Strategies.names()) {
                runFigure(placement, placement.equals("overlap") ? overlap : separated, strategy, bfs);
            }
        }
        out.println();
        if (mover) {
            mover();
        }
    }

    /** Prints the bytes one paper-size run allocates per placement and strategy; see {@link AllocationBench}. */
    public void memory() {
        new AllocationBench(map, overlap, separated, out).run();
    }

    /** The report's title and machine line. */
    public void header() {
        out.println("# area-protection bench");
        out.println();
        out.printf(Locale.ROOT, "machine: %d cores, %s %s, Java %s, max heap %d MB; %d warm-up and %d timed rounds%n%n",
                Runtime.getRuntime().availableProcessors(), System.getProperty("os.name"), System.getProperty("os.arch"),
                System.getProperty("java.version"), Runtime.getRuntime().maxMemory() >> 20, warmup, rounds);
    }

    private Timing floorField() {
        int goal = overlap.targets().freeCells(map)[0];
        int[] queue = new int[map.cells()];
        double[] ms = new double[rounds];
        for (int r = -warmup; r < rounds; r++) {
            long t0 = System.nanoTime();
            DistanceFields.bfs(map, goal, new int[map.cells()], queue);
            long t1 = System.nanoTime();
            if (r >= 0) {
                ms[r] = (t1 - t0) / 1e6;
            }
        }
        return Timing.of(ms);
    }

    private void runFigure(String name, Placement p, String strategy, Timing bfs) {
        double[] alloc = new double[rounds];
        double[] sim = new double[rounds];
        double[] ratio = new double[rounds];
        int goals = 0;
        for (int r = -warmup; r < rounds; r++) {
            GridMap fresh = new GridMap(map.name(), map.width(), map.height(), map.passability());
            Instance inst = InstanceGenerator.generate(fresh, p, 100, 100, 150, 1000 + Math.max(r, 0));
            RunResult res = new Simulation(inst, Strategies.create(strategy, Params.empty()), 1).run();
            goals = distinctGoals(inst, res.allocation().goals());
            if (r >= 0) {
                alloc[r] = res.allocationNanos() / 1e6;
                sim[r] = res.simulationNanos() / 1e6;
                ratio[r] = (alloc[r] + sim[r]) / (bfs.median() * goals);
            }
        }
        Timing a = Timing.of(alloc);
        Timing s = Timing.of(sim);
        Timing q = Timing.of(ratio);
        out.printf(Locale.ROOT, "| %s | %s | %s | %s | %d | %.1f ms | %.2f (%.2f-%.2f) |%n", name, strategy, a, s, goals,
                bfs.median() * goals, q.median(), q.min(), q.max());
    }

    private static int distinctGoals(Instance inst, int[] defenderGoals) {
        int[] all = new int[inst.attackers() + defenderGoals.length];
        for (int a = 0; a < inst.attackers(); a++) {
            all[a] = inst.attackerTarget(a);
        }
        System.arraycopy(defenderGoals, 0, all, inst.attackers(), defenderGoals.length);
        Arrays.sort(all);
        int n = 0;
        for (int i = 0; i < all.length; i++) {
            if (i == 0 || all[i] != all[i - 1]) {
                n++;
            }
        }
        return n;
    }

    private void mover() {
        GridMap big = BenchLayouts.largeRandomMap(1024, 0.10, 42);
        out.println("## mover (" + big + ", " + moverSteps + " steps)");
        out.println();
        out.println("Tiled: the crowd of 200 (100 attackers and 100 defenders in a square, the attackers' targets in a"
                + " square beside it, each defender sent to a random target of its own tile) copied into 1, 10 and 100"
                + " tiles of 100 x 100 cells, so trips stay as long as the crowd grows: the cost per agent-step"
                + " should stay flat.");
        out.println();
        moverTable(big, true, Params.empty(), crowdSizes);
        if (!quick) {
            out.println("Tiled again with `move.lazyExact=true`: the exact distance, computed lazily, instead of the team"
                    + " field and Manhattan distance (the runs' moves then equal those with a BFS field per goal).");
            out.println();
            moverTable(big, true, Params.of(java.util.Map.of(MoverParameters.LAZY_EXACT.key(), "true")), crowdSizes);
        }
        out.println("One crowd: all agents in one square, targets in one square beside it, defenders sent to random"
                + " targets (the `random` strategy); squares and trips grow with the square root of the crowd."
                + (quick ? " Up to 2,000 agents with `--quick`." : ""));
        out.println();
        moverTable(big, false, Params.empty(), quick ? Arrays.stream(crowdSizes).filter(a -> a <= 2_000).toArray() : crowdSizes);
    }

    private void moverTable(GridMap big, boolean tiled, Params params, int[] sizes) {
        out.println("| agents | heuristic | simulation | per agent-step | CPU per agent-step | least CPU per agent-step | expansions per agent-step | " + HeapPeak.HEADER + " |");
        out.println("|---:|---|---:|---:|---:|---:|---:|---:|");
        for (int agents : sizes) {
            int m = agents / 2;
            int n = agents - m;
            Instance inst;
            Strategy strategy;
            if (tiled) {
                int tiles = Math.max(1, agents / 200);
                int[][] goals = new int[1][];
                inst = BenchLayouts.tiledInstance(big, tiles, moverSteps, 7, goals);
                strategy = new FixedGoals(goals[0]);
                m = inst.attackers();
                n = inst.defenders();
            } else {
                inst = InstanceGenerator.generate(big, BenchLayouts.crowdPlacement(big, m, n), m, n, moverSteps, 7);
                strategy = Strategies.create("random", Params.empty());
            }
            // warm-up runs fill the map's distance caches and let the JIT settle; small crowds need more, and
            // being cheap they get more timed rounds too, so that the median holds on a shared machine. A run
            // of 200 agents takes about 13 ms: ten warm-up runs left it to the JIT (0.44-0.61 us per
            // agent-step for the same jar), forty leave the timed rounds to compiled code
            int moverRounds = agents >= 20_000 ? (quick ? 1 : 3) : agents >= 2_000 ? rounds : 15 * rounds;
            int warmRuns = agents >= 20_000 ? (tiled ? 1 : 0) : agents >= 2_000 ? 2 : 40;
            if (!tiled && agents >= 20_000) {
                moverRounds = 1; // minutes per run: long trips through a dense crowd; its team fields are cheap
            } else if (!tiled && agents >= 2_000 && quick) {
                moverRounds = 1; // seconds per run; keeps --quick under a minute
                warmRuns = 1;
            }
            double[] ms = new double[moverRounds];
            double[] cpuMs = new double[moverRounds];
            java.lang.management.ThreadMXBean threads = ManagementFactory.getThreadMXBean();
            long expansions = 0;
            String peak;
            try (HeapPeak heap = HeapPeak.start()) {
                // a warm-up run first (it also fills the map's distance caches), then the timed rounds
                for (int r = -warmRuns; r < moverRounds; r++) {
                    long c0 = threads.getCurrentThreadCpuTime();
                    RunResult res = new Simulation(inst, strategy, 1).params(params).run();
                    long c1 = threads.getCurrentThreadCpuTime();
                    if (r >= 0) {
                        ms[r] = res.simulationNanos() / 1e6;
                        cpuMs[r] = (c1 - c0) / 1e6; // the whole run on this thread: allocation (fixed goals) is next to nothing
                        expansions = res.expansions();
                    }
                }
                peak = heap.column();
            } catch (OutOfMemoryError e) {
                out.printf(Locale.ROOT, "| %d | - | out of memory | - | - | - | - | - |%n", m + n);
                continue;
            }
            Timing t = Timing.of(ms);
            Timing cpu = Timing.of(cpuMs);
            double agentSteps = (double) (m + n) * moverSteps;
            // the least thread CPU of the timed rounds: on a shared machine the steadiest figure of what a run costs
            out.printf(Locale.ROOT, "| %d | %s | %s | %.3f us | %.3f us | %.3f us | %.1f | %s |%n", m + n, heuristicName(inst, params), t,
                    t.median() * 1e3 / agentSteps, cpu.median() * 1e3 / agentSteps, cpu.min() * 1e3 / agentSteps, expansions / agentSteps,
                    peak);
        }
        out.println();
    }

    private static String heuristicName(Instance inst, Params params) {
        // defenders' goals are attackers' targets in both layouts, so the distinct goals are the attackers'
        return org.areaprotection.move.MoverSettings.DEFAULTS.fieldPerGoal(inst.map(), inst.attackers())
                ? "BFS field per goal" : MoverParameters.LAZY_EXACT.booleanValue(params) ? "exact, computed lazily" : "team field + Manhattan";
    }

    /** A strategy that sends the defenders to given goals: the mover bench's tiles choose their own. */
    private record FixedGoals(int[] goals) implements Strategy {
        @Override
        public String name() {
            return "tile-random";
        }

        @Override
        public Allocation allocate(DefenderView view, java.util.SplittableRandom rng) {
            return new Allocation(goals.clone(), List.of());
        }
    }
}
