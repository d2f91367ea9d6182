package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.areaprotection.Params;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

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
 *     distance fields cached by a warm-up run;
 * <li><b>memory</b>: peak heap of the largest mover run.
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
    private final PrintStream out;

    /**
     * @param map        the map of the floor and run figures (the whole 512 x 512 dark forest)
     * @param crowdSizes total agents (attackers + defenders) of the mover figures
     */
    public Benchmark(GridMap map, Placement overlap, Placement separated, int warmup, int rounds, int[] crowdSizes, int moverSteps,
            PrintStream out) {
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
        this.out = Objects.requireNonNull(out, "out");
    }

    public void runAll() {
        out.println("# area-protection bench");
        out.println();
        out.printf(Locale.ROOT, "machine: %d cores, %s %s, Java %s, max heap %d MB; %d warm-up and %d timed rounds%n%n",
                Runtime.getRuntime().availableProcessors(), System.getProperty("os.name"), System.getProperty("os.arch"),
                System.getProperty("java.version"), Runtime.getRuntime().maxMemory() >> 20, warmup, rounds);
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
        mover();
    }

    private Timing floorField() {
        int goal = overlap.targets().freeCells(map)[0];
        int[] dist = new int[map.cells()];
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
        Arrays.fill(dist, 0);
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

    /** The map scaled up twice in each direction: each cell becomes a 2 x 2 block, connectivity kept. */
    public static GridMap scaledTwice(GridMap m) {
        int w = m.width() * 2;
        int h = m.height() * 2;
        boolean[] p = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                p[y * w + x] = m.isPassable(x / 2, y / 2);
            }
        }
        return new GridMap(m.name().replace(".map", "") + "-x2", w, h, p);
    }

    /**
     * A generated 1024 x 1024 map with 10% of its cells blocked at random (seeded): large enough for
     * 20,000 agents, open enough that the mover's cost, not the heuristic's error, is what is measured.
     */
    public static GridMap largeRandomMap(int side, double blocked, long seed) {
        java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
        boolean[] p = new boolean[side * side];
        for (int i = 0; i < p.length; i++) {
            p[i] = rng.nextDouble() >= blocked;
        }
        return new GridMap("random-" + side + "-" + Math.round(blocked * 100), side, side, p);
    }

    private void mover() {
        GridMap big = largeRandomMap(1024, 0.10, 42);
        out.println("## mover (" + big + ", defenders sent to random targets, " + moverSteps + " steps, fields cached by a warm-up run)");
        out.println();
        out.println("| agents | heuristic | simulation | per agent-step | peak heap |");
        out.println("|---:|---|---:|---:|---:|");
        List<MemoryPoolMXBean> heap = new ArrayList<>();
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                heap.add(pool);
            }
        }
        String strategy = Strategies.names().contains("random") ? "random" : "greedy";
        for (int agents : crowdSizes) {
            int m = agents / 2;
            int n = agents - m;
            Placement p = crowdPlacement(big, m, n);
            Instance inst = InstanceGenerator.generate(big, p, m, n, moverSteps, 7);
            int moverRounds = agents >= 20_000 ? Math.min(rounds, 1) : rounds;
            double[] ms = new double[moverRounds];
            boolean exact = (long) agents * big.cells() <= org.areaprotection.move.LraStarMover.EXACT_FIELD_BUDGET;
            System.gc();
            heap.forEach(MemoryPoolMXBean::resetPeakUsage);
            try {
                // the smaller crowds warm the JIT up; the largest runs once
                for (int r = agents >= 20_000 ? 0 : -Math.max(1, warmup); r < moverRounds; r++) {
                    RunResult res = new Simulation(inst, Strategies.create(strategy, Params.empty()), 1).run();
                    if (r >= 0) {
                        ms[r] = res.simulationNanos() / 1e6;
                    }
                }
            } catch (OutOfMemoryError e) {
                out.printf(Locale.ROOT, "| %d | - | out of memory | - | - |%n", agents);
                continue;
            }
            long peak = 0;
            for (MemoryPoolMXBean pool : heap) {
                peak += pool.getPeakUsage().getUsed();
            }
            Timing t = Timing.of(ms);
            double perStep = t.median() * 1e3 / ((double) agents * moverSteps);
            out.printf(Locale.ROOT, "| %d | %s | %s | %.3f us | %d MB |%n", agents, exact ? "exact fields" : "team field + Manhattan",
                    t, perStep, peak >> 20);
        }
        out.println();
    }

    /**
     * Two squares side by side, sized for the crowd: attackers and defenders overlap in the left one,
     * the targets fill the right one, so trips are about one square long whatever the crowd.
     */
    static Placement crowdPlacement(GridMap big, int m, int n) {
        double free = (double) big.freeCells() / big.cells();
        int side = (int) Math.ceil(Math.sqrt((m + n) / free * 1.3));
        int tside = (int) Math.ceil(Math.sqrt(m / free * 1.3));
        int x0 = Math.max(0, big.width() / 2 - side - 4);
        int y0 = Math.max(0, big.height() / 2 - side / 2);
        Rect starts = clamp(big, x0, y0, side);
        Rect targets = clamp(big, big.width() / 2 + 4, big.height() / 2 - tside / 2, tside);
        return new Placement(starts, starts, targets);
    }
    private static Rect clamp(GridMap m, int x0, int y0, int side) {
        x0 = Math.max(0, Math.min(x0, m.width() - side));
        y0 = Math.max(0, Math.min(y0, m.height() - side));
        return new Rect(x0, y0, Math.min(m.width() - 1, x0 + side - 1), Math.min(m.height() - 1, y0 + side - 1));
    }
}
