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
 *     distance fields cached by a warm-up run;
 * <li><b>memory</b>: peak heap of the largest mover run;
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
        List<MemoryPoolMXBean> heap = new ArrayList<>();
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                heap.add(pool);
            }
        }
        out.println("## mover (" + big + ", " + moverSteps + " steps)");
        out.println();
        out.println("Tiled: the crowd of 200 (100 attackers and 100 defenders in a square, the attackers' targets in a"
                + " square beside it, each defender sent to a random target of its own tile) copied into 1, 10 and 100"
                + " tiles of 100 x 100 cells, so trips stay as long as the crowd grows: the cost per agent-step"
                + " should stay flat.");
        out.println();
        moverTable(big, heap, true, Params.empty(), crowdSizes);
        if (!quick) {
            out.println("Tiled again with `move.lazyExact=true`: the exact distance, computed lazily, instead of the team"
                    + " field and Manhattan distance (the runs' moves then equal those with a BFS field per goal).");
            out.println();
            moverTable(big, heap, true, Params.of(java.util.Map.of(MoverParameters.LAZY_EXACT.key(), "true")), crowdSizes);
        }
        out.println("One crowd: all agents in one square, targets in one square beside it, defenders sent to random"
                + " targets (the `random` strategy); squares and trips grow with the square root of the crowd."
                + (quick ? " Up to 2,000 agents with `--quick`." : ""));
        out.println();
        moverTable(big, heap, false, Params.empty(), quick ? Arrays.stream(crowdSizes).filter(a -> a <= 2_000).toArray() : crowdSizes);
    }

    private void moverTable(GridMap big, List<MemoryPoolMXBean> heap, boolean tiled, Params params, int[] sizes) {
        out.println("| agents | heuristic | simulation | per agent-step | expansions per agent-step | peak heap |");
        out.println("|---:|---|---:|---:|---:|---:|");
        for (int agents : sizes) {
            int m = agents / 2;
            int n = agents - m;
            Instance inst;
            Strategy strategy;
            if (tiled) {
                int tiles = Math.max(1, agents / 200);
                int[][] goals = new int[1][];
                inst = tiledInstance(big, tiles, moverSteps, 7, goals);
                strategy = new FixedGoals(goals[0]);
                m = inst.attackers();
                n = inst.defenders();
            } else {
                inst = InstanceGenerator.generate(big, crowdPlacement(big, m, n), m, n, moverSteps, 7);
                strategy = Strategies.create("random", Params.empty());
            }
            // warm-up runs fill the map's distance caches and let the JIT settle; small crowds need more, and
            // being cheap they get more timed rounds too, so that the median holds on a shared machine
            int moverRounds = agents >= 20_000 ? (quick ? 1 : 3) : agents >= 2_000 ? rounds : 5 * rounds;
            int warmRuns = agents >= 20_000 ? (tiled ? 1 : 0) : agents >= 2_000 ? 2 : 10;
            if (!tiled && agents >= 20_000) {
                moverRounds = 1; // minutes per run: long trips through a dense crowd; its team fields are cheap
            } else if (!tiled && agents >= 2_000 && quick) {
                moverRounds = 1; // seconds per run; keeps --quick under a minute
                warmRuns = 1;
            }
            double[] ms = new double[moverRounds];
            long expansions = 0;
            boolean exact = false;
            System.gc();
            heap.forEach(MemoryPoolMXBean::resetPeakUsage);
            try {
                // a warm-up run first (it also fills the map's distance caches), then the timed rounds
                for (int r = -warmRuns; r < moverRounds; r++) {
                    RunResult res = new Simulation(inst, strategy, 1).params(params).run();
                    if (r >= 0) {
                        ms[r] = res.simulationNanos() / 1e6;
                        expansions = res.expansions();
                    }
                }
            } catch (OutOfMemoryError e) {
                out.printf(Locale.ROOT, "| %d | - | out of memory | - | - | - |%n", m + n);
                continue;
            }
            long peak = 0;
            for (MemoryPoolMXBean pool : heap) {
                peak += pool.getPeakUsage().getUsed();
            }
            Timing t = Timing.of(ms);
            double agentSteps = (double) (m + n) * moverSteps;
            out.printf(Locale.ROOT, "| %d | %s | %s | %.3f us | %.1f | %d MB |%n", m + n, heuristicName(inst, params), t,
                    t.median() * 1e3 / agentSteps, expansions / agentSteps, peak >> 20);
        }
        out.println();
    }

    private static String heuristicName(Instance inst, Params params) {
        // defenders' goals are attackers' targets in both layouts, so the distinct goals are the attackers'
        return org.areaprotection.move.MoverSettings.DEFAULTS.fieldPerGoal(inst.map(), inst.attackers())
                ? "BFS field per goal" : MoverParameters.LAZY_EXACT.booleanValue(params) ? "exact, computed lazily" : "team field + Manhattan";
    }

    /**
     * {@code tiles} copies of the 200-agent crowd, one per 100 x 100 tile of the map (tiles in rows, from the
     * top-left corner), each with its own seeded draw; {@code goalsOut[0]} receives the defenders' goals, each
     * a random target of its own tile.
     */
    static Instance tiledInstance(GridMap big, int tiles, int steps, long seed, int[][] goalsOut) {
        int perRow = big.width() / TILE;
        if (tiles > perRow * (big.height() / TILE)) {
            throw new IllegalArgumentException(tiles + " tiles do not fit " + big);
        }
        int[] as = new int[tiles * 100];
        int[] at = new int[tiles * 100];
        int[] ds = new int[tiles * 100];
        int[] dg = new int[tiles * 100];
        java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
        for (int k = 0; k < tiles; k++) {
            int ox = (k % perRow) * TILE;
            int oy = (k / perRow) * TILE;
            Placement local = crowdPlacement(TILE, TILE, (double) big.freeCells() / big.cells(), 100, 100);
            Placement p = new Placement(shift(local.attackers(), ox, oy), shift(local.defenders(), ox, oy), shift(local.targets(), ox, oy));
            Instance one = InstanceGenerator.generate(big, p, 100, 100, steps, rng.nextLong());
            int[] order = permutation(100, rng);
            for (int i = 0; i < 100; i++) {
                as[k * 100 + i] = one.attackerStart(i);
                at[k * 100 + i] = one.attackerTarget(i);
                ds[k * 100 + i] = one.defenderStart(i);
            }
            for (int i = 0; i < 100; i++) {
                dg[k * 100 + i] = at[k * 100 + order[i]];
            }
        }
        goalsOut[0] = dg;
        return new Instance(big, as, at, ds, steps);
    }

    private static final int TILE = 100;

    private static int[] permutation(int n, java.util.SplittableRandom rng) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = p[i];
            p[i] = p[j];
            p[j] = t;
        }
        return p;
    }

    private static Rect shift(Rect r, int dx, int dy) {
        return new Rect(r.x0() + dx, r.y0() + dy, r.x1() + dx, r.y1() + dy);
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

    /**
     * Two squares side by side, sized for the crowd: attackers and defenders overlap in the left one,
     * the targets fill the right one, so trips are about one square long whatever the crowd.
     */
    static Placement crowdPlacement(GridMap big, int m, int n) {
        return crowdPlacement(big.width(), big.height(), (double) big.freeCells() / big.cells(), m, n);
    }

    /** The same squares centred in a {@code width x height} area whose cells are free with share {@code free}. */
    static Placement crowdPlacement(int width, int height, double free, int m, int n) {
        int side = (int) Math.ceil(Math.sqrt((m + n) / free * 1.3));
        int tside = (int) Math.ceil(Math.sqrt(m / free * 1.3));
        int x0 = Math.max(0, width / 2 - side - 4);
        int y0 = Math.max(0, height / 2 - side / 2);
        Rect starts = clamp(width, height, x0, y0, side);
        Rect targets = clamp(width, height, width / 2 + 4, height / 2 - tside / 2, tside);
        return new Placement(starts, starts, targets);
    }

    private static Rect clamp(int width, int height, int x0, int y0, int side) {
        x0 = Math.max(0, Math.min(x0, width - side));
        y0 = Math.max(0, Math.min(y0, height - side));
        return new Rect(x0, y0, Math.min(width - 1, x0 + side - 1), Math.min(height - 1, y0 + side - 1));
    }
}
