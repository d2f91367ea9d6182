package org.areaprotection.bench;

import java.io.PrintStream;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.attack.AttackerStrategy;
import org.areaprotection.attack.AttackerView;
import org.areaprotection.attack.Orders;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

/**
 * {@code bench --only attack}: the attackers' strategies' cost. (1) One {@code reassign} re-matching of
 * 100 attackers to 100 targets on a 100 x 100 map with 10% random obstacles and 50 defenders as walls
 * (the distances from 100 targets and the exact assignment), through the public API. (2) Whole paper-size runs (100 attackers,
 * 50 defenders, 150 steps) on a given map per defence, the simulation's thread CPU time with each
 * attacker strategy against the one-sided run ({@code fixed}), and how much of it the attackers' own
 * planning takes (their strategy's {@code replan}, timed through a wrapper), so the rest, the mover's
 * and the defenders' share, can be set beside the one-sided run's.
 */
public final class AttackBench {
    private final int warmup;
    private final int rounds;
    private final PrintStream out;
    private final Params params;

    /** {@code params}: the attacker strategies' parameters (e.g. {@code reassign.every}), for every run. */
    public AttackBench(int warmup, int rounds, PrintStream out, Params params) {
        this.warmup = warmup;
        this.rounds = rounds;
        this.out = Objects.requireNonNull(out, "out");
        this.params = Objects.requireNonNull(params, "params");
    }

    /** Prints both figures; {@code map} and {@code placement} are those of the whole runs. */
    public void run(GridMap map, Placement placement) {
        out.println("## attackers");
        out.println();
        out.println("one reassign re-matching, 100 attackers to 100 targets, 100 x 100 map (10% obstacles), 50 defenders as walls: "
                + rematch());
        out.println();
        out.println("whole runs on " + map + " (100 attackers, 50 defenders, 150 steps), simulation thread CPU time (allocation aside); "
                + "in brackets the attackers' planning (their strategy's replan) within it:");
        out.println();
        out.println("| defence | fixed | reassign | detour | reassign / fixed | detour / fixed | without planning: reassign / fixed | detour / fixed |");
        out.println("|---|---:|---:|---:|---:|---:|---:|---:|");
        for (String defence : List.of("greedy", "bottleneck", "min-cut", "multi-stage")) {
            double[] med = new double[3];
            double[] rest = new double[3];
            String[] cells = new String[3];
            int i = 0;
            for (String attack : AttackerStrategies.names()) {
                double[][] t = runs(map, placement, defence, attack);
                Benchmark.Timing all = Benchmark.Timing.of(t[0]);
                Benchmark.Timing planning = Benchmark.Timing.of(t[1]);
                med[i] = all.median();
                rest[i] = Benchmark.Timing.of(t[2]).median();
                cells[i++] = all + (attack.equals(AttackerStrategies.defaultName()) ? "" : String.format(Locale.ROOT, " [%.2f]", planning.median()));
            }
            out.printf(Locale.ROOT, "| %s | %s | %s | %s | %.2f | %.2f | %.2f | %.2f |%n", defence, cells[0], cells[1], cells[2], med[1] / med[0],
                    med[2] / med[0], rest[1] / rest[0], rest[2] / rest[0]);
        }
        out.println();
    }

    private String rematch() {
        SplittableRandom rng = new SplittableRandom(7);
        boolean[] passable = new boolean[100 * 100];
        for (int c = 0; c < passable.length; c++) {
            passable[c] = rng.nextDouble() >= 0.1;
        }
        GridMap map = new GridMap("random-100", 100, 100, passable);
        Instance inst = InstanceGenerator.generate(map, new Placement(new Rect(0, 0, 99, 29), new Rect(0, 40, 99, 59),
                new Rect(0, 70, 99, 99)), 100, 50, 150, 1);
        int m = inst.attackers();
        int[] cells = inst.starts();
        // a re-matching is a few milliseconds: enough rounds for the JIT to compile it before timing
        int warm = Math.max(warmup, 30);
        int timed = Math.max(rounds, 15);
        double[] ms = new double[timed];
        double[] cpu = new double[timed];
        java.lang.management.ThreadMXBean threads = java.lang.management.ManagementFactory.getThreadMXBean();
        for (int r = -warm; r < timed; r++) {
            AttackerStrategy s = AttackerStrategies.create("reassign", params);
            AttackerView view = new AttackerView(map, m, inst.attackerTargets(), cells, inst.attackerTargets(), fill(m, -1), new int[m],
                    new int[m], new int[] {1});
            s.start(view, rng);
            Orders orders = new Orders(inst.attackerTargets());
            long c0 = threads.getCurrentThreadCpuTime();
            long t0 = System.nanoTime();
            s.replan(view, orders); // step 1: a re-matching is due
            long t1 = System.nanoTime();
            long c1 = threads.getCurrentThreadCpuTime();
            if (orders.takeChanges() == 0) {
                throw new IllegalStateException("the re-matching changed nothing: the benchmark measures nothing");
            }
            if (r >= 0) {
                ms[r] = (t1 - t0) / 1e6;
                cpu[r] = (c1 - c0) / 1e6;
            }
        }
        return Benchmark.Timing.of(cpu) + " CPU (wall " + Benchmark.Timing.of(ms) + ")";
    }

    /** Per round: the simulation's CPU ms, the attackers' planning CPU ms within it, and the difference. */
    private double[][] runs(GridMap map, Placement placement, String defence, String attack) {
        double[][] ms = new double[3][rounds];
        for (int r = -warmup; r < rounds; r++) {
            Instance inst = InstanceGenerator.generate(map, placement, 100, 50, 150, 1 + Math.max(r, 0));
            TimedAttack timed = new TimedAttack(AttackerStrategies.create(attack, params));
            RunResult res = new Simulation(inst, Strategies.create(defence, Params.empty()), 1).attackers(timed).run();
            if (r >= 0) {
                ms[0][r] = res.simulationCpuNanos() / 1e6;
                ms[1][r] = timed.cpuNanos / 1e6;
                ms[2][r] = ms[0][r] - ms[1][r];
            }
        }
        return ms;
    }

    /** An attacker strategy that sums the thread CPU time of its {@code replan} calls. */
    private static final class TimedAttack implements AttackerStrategy {
        private static final java.lang.management.ThreadMXBean THREADS = java.lang.management.ManagementFactory.getThreadMXBean();
        private final AttackerStrategy inner;
        long cpuNanos;

        TimedAttack(AttackerStrategy inner) {
            this.inner = inner;
        }

        @Override
        public String name() {
            return inner.name();
        }

        @Override
        public void start(AttackerView view, SplittableRandom rng) {
            long t0 = THREADS.getCurrentThreadCpuTime();
            inner.start(view, rng);
            cpuNanos += THREADS.getCurrentThreadCpuTime() - t0;
        }

        @Override
        public void replan(AttackerView view, Orders orders) {
            long t0 = THREADS.getCurrentThreadCpuTime();
            inner.replan(view, orders);
            cpuNanos += THREADS.getCurrentThreadCpuTime() - t0;
        }

        @Override
        public boolean replans() {
            return inner.replans();
        }

        @Override
        public List<String> explanation() {
            return inner.explanation();
        }
    }

    private static int[] fill(int n, int v) {
        int[] a = new int[n];
        java.util.Arrays.fill(a, v);
        return a;
    }
}
