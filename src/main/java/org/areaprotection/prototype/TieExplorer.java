package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.strategy.Strategies;

/**
 * Which choices at SIM's tied decisions reproduce a given run of the prototype. The prototype breaks
 * those ties by the iteration order of a hash map keyed by identity-hashed cells, which no rerun of ours
 * can know; trying the alternatives (depth first, in first-reached order) tells whether some order
 * gives the prototype's counts, and which.
 */
public final class TieExplorer {
    /**
     * The outcome.
     *
     * @param ties       tied decisions in the run with the default choices
     * @param runs       runs tried
     * @param choices    the candidate index taken at each tied decision by the first run that matched, or
     *                   null if none of the runs tried matched
     */
    public record Outcome(int ties, int runs, int[] choices) {
    }

    private TieExplorer() {
    }

    /**
     * Searches up to {@code maxRuns} runs of {@code bottleneck} under prototype semantics for one whose
     * count after every round equals {@code perRound} (rounds after its end repeat its last count).
     */
    public static Outcome explore(Instance instance, int[] perRound, int maxRuns) {
        List<int[]> stack = new ArrayList<>();
        stack.add(new int[0]);
        int runs = 0;
        int ties = -1;
        while (!stack.isEmpty() && runs < maxRuns) {
            int[] script = stack.remove(stack.size() - 1);
            List<Integer> sizes = new ArrayList<>();
            PathFrequency.TieBreak scripted = (tie, candidates) -> tie < script.length ? script[tie] : 0;
            RunResult r = PrototypeRun.play(instance, Strategies.create("bottleneck", Params.empty()), Params.empty(), 1,
                    false, true, scripted, sizes);
            runs++;
            if (ties < 0) {
                ties = sizes.size();
            }
            if (matches(r, perRound)) {
                int[] full = new int[sizes.size()];
                System.arraycopy(script, 0, full, 0, Math.min(script.length, full.length));
                return new Outcome(ties, runs, full);
            }
            // branch on the tied decisions after the scripted prefix, latest first (depth first)
            for (int t = sizes.size() - 1; t >= script.length; t--) {
                for (int c = sizes.get(t) - 1; c >= 1; c--) {
                    int[] next = new int[t + 1];
                    System.arraycopy(script, 0, next, 0, script.length);
                    next[t] = c;
                    stack.add(next);
                }
            }
        }
        return new Outcome(Math.max(ties, 0), runs, null);
    }

    static boolean matches(RunResult r, int[] perRound) {
        for (int t = 1; t <= r.instance().steps(); t++) {
            int expected = perRound.length == 0 ? 0 : perRound[Math.min(t, perRound.length) - 1];
            if (r.arrivedBy(t) != expected) {
                return false;
            }
        }
        return true;
    }
}
