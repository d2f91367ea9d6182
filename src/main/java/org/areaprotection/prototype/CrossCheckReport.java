package org.areaprotection.prototype;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.instance.PrototypeFile;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Semantics;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;

/**
 * The cross-check of a folder ({@code instances/NAME.txt} and {@code prototype-runs.csv}, see
 * {@link CrossCheckRuns}): every row replayed under both semantics (seed 1), compared round for round
 * with the prototype's counts, as Markdown. Where SIM differs and its run had tied most-used cells, the
 * {@link TieExplorer} says whether another tie order reproduces the prototype.
 */
public final class CrossCheckReport {
    /** One compared row. */
    public record Line(CrossCheckRuns.Row prototype, RunResult ours, RunResult standard, double oursMillis,
            double standardMillis, int ties, TieExplorer.Outcome explored) {
        /** The first round at which ours under prototype semantics differs, 0 if none (or the prototype failed). */
        public int firstDifference() {
            return firstDifference(ours);
        }

        public int firstStandardDifference() {
            return firstDifference(standard);
        }

        private int firstDifference(RunResult r) {
            if (prototype.failure() != null) {
                return 0;
            }
            for (int t = 1; t <= r.instance().steps(); t++) {
                if (r.arrivedBy(t) != prototype.after(t)) {
                    return t;
                }
            }
            return 0;
        }
    }

    private CrossCheckReport() {
    }

    /**
     * Replays every row of the folder.
     *
     * @throws InputException for a missing file or a malformed row or instance
     */
    public static List<Line> replay(Path dir) {
        Path csv = dir.resolve("prototype-runs.csv");
        if (!Files.isDirectory(dir)) {
            throw new InputException(dir + ": no such folder (expected instances/ and prototype-runs.csv)");
        }
        List<Line> lines = new ArrayList<>();
        for (CrossCheckRuns.Row row : CrossCheckRuns.read(csv)) {
            Path file = dir.resolve("instances").resolve(row.instance() + ".txt");
            if (!Files.isRegularFile(file)) {
                throw new InputException(csv + ": instance " + row.instance() + " has no file " + file);
            }
            Instance instance = PrototypeFile.load(file);
            String name = row.registryName();
            List<Integer> ties = new ArrayList<>();
            long t0 = System.nanoTime();
            RunResult ours = PrototypeRun.play(instance, Strategies.create(name, Params.empty()), Params.empty(), 1, false,
                    true, PathFrequency.FIRST_REACHED, ties);
            long t1 = System.nanoTime();
            RunResult standard = new Simulation(instance, Strategies.create(name, Params.empty()), 1)
                    .semantics(Semantics.STANDARD).run();
            long t2 = System.nanoTime();
            TieExplorer.Outcome explored = null;
            Line line = new Line(row, ours, standard, (t1 - t0) / 1e6, (t2 - t1) / 1e6, ties.size(), null);
            if (line.firstDifference() > 0 && !ties.isEmpty()) {
                explored = TieExplorer.explore(instance, row.perRound(), 200);
                line = new Line(row, ours, standard, line.oursMillis(), line.standardMillis(), ties.size(), explored);
            }
            lines.add(line);
        }
        return lines;
    }

    /**
     * The report as Markdown: a summary, a table, and the per-round counts as change points; the same
     * text for the same folder on every machine (our wall times are in {@link Line}, not in the text).
     */
    public static String markdown(Path dir, List<Line> lines) {
        StringBuilder sb = new StringBuilder();
        int[] equal = new int[3];
        int[] compared = new int[3];
        int[] standardEqualFinal = new int[3];
        for (Line l : lines) {
            int s = CrossCheckRuns.PROTOTYPE_NAMES.indexOf(l.prototype().strategy());
            if (l.prototype().failure() != null) {
                continue;
            }
            compared[s]++;
            if (l.firstDifference() == 0) {
                equal[s]++;
            }
            if (l.standard().arrived() == l.prototype().after(l.standard().instance().steps())) {
                standardEqualFinal[s]++;
            }
        }
        sb.append("Cross-check folder `").append(dir).append("`: ").append(lines.size()).append(" prototype runs.\n\n");
        sb.append("| strategy | rows compared | equal round for round, `--semantics prototype` | equal final count, `--semantics standard` |\n");
        sb.append("|---|---|---|---|\n");
        for (int s = 0; s < 3; s++) {
            sb.append("| ").append(CrossCheckRuns.PROTOTYPE_NAMES.get(s)).append(" (").append(CrossCheckRuns.REGISTRY_NAMES.get(s))
                    .append(") | ").append(compared[s]).append(" | ").append(equal[s]).append(" | ").append(standardEqualFinal[s]).append(" |\n");
        }
        sb.append("\n| instance | strategy | prototype: arrived (rounds) | prototype semantics | standard semantics | prototype s |\n");
        sb.append("|---|---|---|---|---|---|\n");
        for (Line l : lines) {
            CrossCheckRuns.Row p = l.prototype();
            sb.append("| ").append(p.instance()).append(" | ").append(p.strategy()).append(" | ");
            if (p.failure() != null) {
                sb.append("failed: ").append(p.failure()).append(" | ").append(l.ours().arrived()).append(", our run completes | ")
                        .append(l.standard().arrived()).append(" | - |");
            } else {
                sb.append(p.after(150)).append(" (").append(p.perRound().length).append(") | ");
                sb.append(verdict(l.ours(), l.firstDifference(), p));
                if (l.ties() > 0) {
                    sb.append("; ").append(l.ties()).append(" tied SIM decision(s)");
                    if (l.explored() != null) {
                        sb.append(l.explored().choices() != null
                                ? ", reproduced by tie choices " + java.util.Arrays.toString(l.explored().choices())
                                : ", not reproduced in " + l.explored().runs() + " tie orders");
                    }
                }
                sb.append(" | ").append(verdict(l.standard(), l.firstStandardDifference(), p)).append(" | ")
                        .append(String.format(Locale.ROOT, "%.1f", p.seconds())).append(" |");
            }
            sb.append('\n');
        }
        sb.append("\nPer-round counts as change points `count@round` (0 before the first), prototype / ours under\n");
        sb.append("prototype semantics / ours under standard semantics:\n\n```\n");
        for (Line l : lines) {
            CrossCheckRuns.Row p = l.prototype();
            sb.append(p.instance()).append(' ').append(p.strategy()).append('\n');
            sb.append("  prototype  ").append(p.failure() != null ? "failed: " + p.failure() : changes(p)).append('\n');
            sb.append("  ours/proto ").append(changes(l.ours())).append('\n');
            sb.append("  ours/std   ").append(changes(l.standard())).append('\n');
        }
        sb.append("```\n");
        return sb.toString();
    }

    private static String verdict(RunResult r, int firstDifference, CrossCheckRuns.Row p) {
        if (firstDifference == 0) {
            return r.arrived() + ", equal in every round";
        }
        return r.arrived() + ", differs from round " + firstDifference + " (" + p.after(firstDifference) + " vs " + r.arrivedBy(firstDifference) + ")";
    }

    private static String changes(CrossCheckRuns.Row p) {
        StringBuilder sb = new StringBuilder();
        int last = 0;
        for (int t = 1; t <= p.perRound().length; t++) {
            if (p.after(t) != last) {
                last = p.after(t);
                sb.append(last).append('@').append(t).append(' ');
            }
        }
        return sb.length() == 0 ? "none" : sb.toString().trim();
    }

    private static String changes(RunResult r) {
        StringBuilder sb = new StringBuilder();
        int last = 0;
        for (int t = 1; t <= r.instance().steps(); t++) {
            int n = r.arrivedBy(t);
            if (n != last) {
                last = n;
                sb.append(n).append('@').append(t).append(' ');
            }
        }
        return sb.length() == 0 ? "none" : sb.toString().trim();
    }
}
