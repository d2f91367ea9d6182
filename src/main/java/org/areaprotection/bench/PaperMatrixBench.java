package org.areaprotection.bench;

import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.areaprotection.Params;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Job;
import org.areaprotection.experiment.ScenarioJobs;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.RunResult;

/**
 * The {@code paper-matrix} bench part: the paper's matrix (a scenario, normally scenarios/paper.scenario)
 * played on one thread, seeds {@code 1..seeds} of every cell, per strategy. Every job is timed by the
 * thread's CPU clock ({@link ThreadMXBean#getCurrentThreadCpuTime}: the machine is shared, so wall time
 * is noisy) and by wall time, instance building included; the table gives per strategy the mean CPU and
 * wall time per run, its ratio to {@code greedy}'s CPU on the same cells, the reallocation calls' share,
 * expansions per agent-step, searches and failed searches per run, and reallocations per run.
 *
 * <p>A warm-up pass plays seed 1 of every cell once per strategy before the timed pass, so the JIT has
 * settled and the maps' distance caches hold what the paper command's later runs find there too.
 */
public final class PaperMatrixBench {
    private final PrintStream out;

    public PaperMatrixBench(PrintStream out) {
        this.out = Objects.requireNonNull(out, "out");
    }

    private static final class Sums {
        int runs;
        long cpu;
        long simCpu;
        long wall;
        long realloc;
        long simWall;
        long agentSteps;
        long expansions;
        long searches;
        long failed;
        long reallocations;
    }

    /**
     * Plays the scenario's jobs whose seed is at most {@code seeds}, after a warm-up pass of seed 1.
     * O(jobs) runs on the calling thread.
     *
     * @param seeds at least 1
     */
    public void run(Scenario scenario, int seeds) {
        if (seeds < 1) {
            throw new IllegalArgumentException("seeds must be at least 1, got " + seeds);
        }
        List<Job> all = ScenarioJobs.of(scenario, List.of(), Params.empty());
        List<Job> timed = new ArrayList<>();
        List<Job> warm = new ArrayList<>();
        for (Job j : all) {
            if (j.seed() <= seeds) {
                timed.add(j);
            }
            if (j.seed() == scenario.seeds()[0]) {
                warm.add(j);
            }
        }
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long w0 = System.nanoTime();
        long c0 = mx.getCurrentThreadCpuTime();
        for (Job j : warm) {
            ExperimentRunner.play(j);
        }
        double warmWall = (System.nanoTime() - w0) / 1e9;
        double warmCpu = (mx.getCurrentThreadCpuTime() - c0) / 1e9;
        Map<String, Sums> by = new LinkedHashMap<>();
        for (String s : scenario.strategies()) {
            by.put(s, new Sums());
        }
        for (Job j : timed) {
            long t0 = System.nanoTime();
            long cpu0 = mx.getCurrentThreadCpuTime();
            RunResult r = ExperimentRunner.play(j);
            long cpu = mx.getCurrentThreadCpuTime() - cpu0;
            long wall = System.nanoTime() - t0;
            Sums s = by.computeIfAbsent(j.strategy(), k -> new Sums());
            s.runs++;
            s.cpu += cpu;
            s.simCpu += r.simulationCpuNanos();
            s.wall += wall;
            s.realloc += r.reallocationNanos();
            s.simWall += r.simulationNanos();
            s.agentSteps += (long) (j.attackers() + j.defenders()) * j.steps();
            s.expansions += r.expansions();
            s.searches += r.searches();
            s.failed += r.failedSearches();
            s.reallocations += r.reallocations();
        }
        out.printf(Locale.ROOT, "## paper matrix (%s, seeds 1..%d of every cell, one thread)%n%n", scenario.name(), seeds);
        out.printf(Locale.ROOT, "warm-up pass (seed 1, %d runs): %.1f s wall, %.1f s CPU%n%n", warm.size(), warmWall, warmCpu);
        out.println("| strategy | runs | CPU per run | wall per run | CPU / greedy | simulation CPU per run | simulation CPU / greedy"
                + " | reallocation share of simulation wall | expansions per agent-step | searches per run | failed searches per run"
                + " | reallocations per run |");
        out.println("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        Sums greedy = by.get("greedy");
        long cpuTotal = 0;
        long wallTotal = 0;
        for (var e : by.entrySet()) {
            Sums s = e.getValue();
            if (s.runs == 0) {
                continue;
            }
            cpuTotal += s.cpu;
            wallTotal += s.wall;
            double cpuRun = s.cpu / 1e6 / s.runs;
            double simRun = s.simCpu / 1e6 / s.runs;
            String ratio = greedy == null || greedy.runs == 0 ? "-"
                    : String.format(Locale.ROOT, "%.2f", cpuRun / (greedy.cpu / 1e6 / greedy.runs));
            String simRatio = greedy == null || greedy.runs == 0 ? "-"
                    : String.format(Locale.ROOT, "%.2f", simRun / (greedy.simCpu / 1e6 / greedy.runs));
            out.printf(Locale.ROOT, "| %s | %d | %.1f ms | %.1f ms | %s | %.1f ms | %s | %.0f%% | %.2f | %.0f | %.0f | %.1f |%n",
                    e.getKey(), s.runs, cpuRun, s.wall / 1e6 / s.runs, ratio, simRun, simRatio, 100.0 * s.realloc / Math.max(1, s.simWall),
                    (double) s.expansions / s.agentSteps, (double) s.searches / s.runs, (double) s.failed / s.runs,
                    (double) s.reallocations / s.runs);
        }
        out.printf(Locale.ROOT, "%ntimed pass: %d runs, %.1f s CPU, %.1f s wall%n%n", timed.size(), cpuTotal / 1e9, wallTotal / 1e9);
    }
}
