package org.areaprotection.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * Checks a recorded run against every rule of docs/model.md §3: each frame puts every agent on its own passable
 * cell; between frames an agent stays or moves to a 4-neighbour; no two agents swap; in frame 2t-1 only
 * attackers moved and in frame 2t only defenders; an attacker that stood on its target at the end of a
 * phase never leaves it; frame 0 is the instance's starts.
 *
 * <p>{@link #check} lists every violation; the simulation itself runs {@link #checkPhase} after each
 * phase, so no invalid run is ever reported. O(agents) per frame with stamp arrays, nothing allocated per
 * frame.
 */
public final class RunValidator {
    private final Instance instance;
    private final GridMap map;
    private final int[] seenAt;   // cell -> frame stamp
    private final int[] prevOcc;  // cell -> agent in the previous frame (valid where prevStamp matches)
    private final int[] prevStamp;
    private int stamp;
    private Cells cells;
    private int[] targets;

    /**
     * The per-cell stamp arrays, pooled per map (see {@link GridMap#scratch()}): stamps only grow, so a
     * reused array needs no clearing; it is cleared only before the stamp could overflow.
     */
    private static final class Cells {
        final int[] seenAt;
        final int[] prevOcc;
        final int[] prevStamp;
        int stamp;

        Cells(int n) {
            seenAt = new int[n];
            prevOcc = new int[n];
            prevStamp = new int[n];
        }
    }

    public RunValidator(Instance instance) {
        this.instance = Objects.requireNonNull(instance, "instance");
        this.map = instance.map();
        this.cells = map.scratch().take(Cells.class, () -> new Cells(map.cells()));
        if (cells.stamp > Integer.MAX_VALUE / 2) {
            java.util.Arrays.fill(cells.seenAt, 0);
            java.util.Arrays.fill(cells.prevStamp, 0);
            cells.stamp = 0;
        }
        this.seenAt = cells.seenAt;
        this.prevOcc = cells.prevOcc;
        this.prevStamp = cells.prevStamp;
        this.stamp = cells.stamp;
        this.targets = instance.attackerTargets();
    }

    /**
     * The attackers' current targets, read live by {@link #checkPhase} (attackers that re-plan change
     * them during the run); by default the instance's.
     */
    void targets(int[] live) {
        if (live.length != instance.attackers()) {
            throw new IllegalArgumentException(live.length + " targets for " + instance.attackers() + " attackers");
        }
        this.targets = live;
    }

    /**
     * Gives the per-cell arrays back to the map's pool for the next run. Optional; the validator must not
     * be used afterwards. Idempotent.
     */
    public void release() {
        if (cells != null) {
            cells.stamp = stamp;
            map.scratch().give(cells);
            cells = null;
        }
    }

    /** Every violation in the trajectory, in frame order; empty when the run obeys the rules. */
    public static List<String> check(Instance instance, Trajectory trajectory) {
        RunValidator v = new RunValidator(instance);
        List<String> problems = new ArrayList<>();
        if (trajectory.agents() != instance.agents() || trajectory.attackers() != instance.attackers()) {
            problems.add("trajectory has " + trajectory.attackers() + "+" + (trajectory.agents() - trajectory.attackers())
                    + " agents, the instance " + instance.attackers() + "+" + instance.defenders());
            return problems;
        }
        if (trajectory.frames() == 0) {
            problems.add("trajectory is empty");
            return problems;
        }
        int[] prev = trajectory.frame(0);
        int[] starts = instance.starts();
        for (int i = 0; i < starts.length; i++) {
            if (prev[i] != starts[i]) {
                problems.add("frame 0: agent " + i + " at " + describe(instance.map(), prev[i]) + ", but it starts at " + instance.map().format(starts[i]));
            }
        }
        v.checkFrame(0, prev, problems);
        for (int f = 1; f < trajectory.frames(); f++) {
            int[] next = trajectory.frame(f);
            v.checkPhase(f, prev, next, problems);
            prev = next;
        }
        v.release();
        return problems;
    }

    /** Like {@link #check} but throws on the first violation. */
    public static void validate(Instance instance, Trajectory trajectory) {
        List<String> problems = check(instance, trajectory);
        if (!problems.isEmpty()) {
            throw new IllegalStateException("invalid run: " + problems.get(0)
                    + (problems.size() > 1 ? " (and " + (problems.size() - 1) + " more)" : ""));
        }
    }

    /**
     * Checks the transition into frame {@code f} (odd: attackers' phase, even: defenders'), appending
     * violations to {@code problems}.
     */
    public void checkPhase(int f, int[] prev, int[] next, List<String> problems) {
        int m = instance.attackers();
        int agents = instance.agents();
        boolean attackersMove = (f % 2) == 1;
        checkFrame(f, next, problems);
        stamp++;
        for (int i = 0; i < agents; i++) {
            int c = prev[i];
            if (c >= 0 && c < map.cells()) {
                prevOcc[c] = i;
                prevStamp[c] = stamp;
            }
        }
        for (int i = 0; i < agents; i++) {
            int from = prev[i];
            int to = next[i];
            if (from == to) {
                continue;
            }
            boolean attacker = i < m;
            if (attacker != attackersMove) {
                problems.add("frame " + f + ": " + who(i, m) + " moved in the " + (attackersMove ? "attackers'" : "defenders'") + " phase");
            }
            if (attacker && f >= 2 && from == targets[i]) {
                problems.add("frame " + f + ": " + who(i, m) + " left its target after arriving");
            }
            if (!inMap(from) || !inMap(to) || !map.adjacent(from, to)) {
                problems.add("frame " + f + ": " + who(i, m) + " jumped from " + describe(map, from) + " to " + describe(map, to));
                continue;
            }
            if (prevStamp[to] == stamp) {
                int j = prevOcc[to];
                if (next[j] == from && i < j) {
                    problems.add("frame " + f + ": agents " + i + " and " + j + " swapped across " + map.format(from) + "-" + map.format(to));
                }
            }
        }
    }

    private void checkFrame(int f, int[] frame, List<String> problems) {
        stamp++;
        for (int i = 0; i < instance.agents(); i++) {
            int c = frame[i];
            if (!inMap(c)) {
                problems.add("frame " + f + ": agent " + i + " is off the map (" + c + ")");
                continue;
            }
            if (!map.isPassable(c)) {
                problems.add("frame " + f + ": agent " + i + " stands on an obstacle at " + map.format(c));
            }
            if (seenAt[c] == stamp) {
                problems.add("frame " + f + ": two agents on " + map.format(c));
            }
            seenAt[c] = stamp;
        }
    }

    /** The agent's name in a message; built only when there is something to report. */
    private static String who(int agent, int attackers) {
        return agent < attackers ? "attacker " + agent : "defender " + (agent - attackers);
    }

    private boolean inMap(int c) {
        return c >= 0 && c < map.cells();
    }

    private static String describe(GridMap map, int c) {
        return c >= 0 && c < map.cells() ? map.format(c) : "off-map cell " + c;
    }
}
