package org.areaprotection.render;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.sim.Trajectory;

/**
 * Everything a picture of a run shows: the map, each attacker's target, the defenders' goals, the cell
 * groups the strategy held together (bottlenecks; may be empty) and the recorded trajectory.
 *
 * <p>A scene is built either from a recorded {@link RunResult} ({@link #of(RunResult)}) or from a plan
 * file ({@link #of(GridMap, PlanFile.Plan, String)}); both give equal scenes for the same run, except
 * that a plan file does not carry the groups. Pictures are drawn per <em>step</em> s = 0..T: the
 * configuration after the defenders' phase of step s (trajectory frame 2s), s = 0 being the start.
 *
 * <p>Arrays are copied in and out; a scene is immutable.
 */
public final class RunScene {
    private final GridMap map;
    private final int attackers;
    private final int[] targets;
    private final int[] defenderGoals;
    private final List<int[]> groups;
    private final Trajectory trajectory;

    /**
     * @param targets       attacker a's target at index a ({@code trajectory.attackers()} entries)
     * @param defenderGoals defender d's goal at index d
     * @param groups        cell groups to outline (cells of {@code map}), possibly empty
     * @throws IllegalArgumentException when the sizes disagree with the trajectory or a cell is off the map
     */
    public RunScene(GridMap map, int[] targets, int[] defenderGoals, List<int[]> groups, Trajectory trajectory) {
        this.map = Objects.requireNonNull(map, "map");
        this.trajectory = Objects.requireNonNull(trajectory, "trajectory");
        this.targets = Objects.requireNonNull(targets, "targets").clone();
        this.defenderGoals = Objects.requireNonNull(defenderGoals, "defenderGoals").clone();
        this.attackers = trajectory.attackers();
        if (this.targets.length != attackers || this.defenderGoals.length != trajectory.agents() - attackers) {
            throw new IllegalArgumentException(this.targets.length + " targets and " + this.defenderGoals.length
                    + " defender goals for a trajectory of " + attackers + "+" + (trajectory.agents() - attackers) + " agents");
        }
        if (trajectory.frames() == 0 || trajectory.frames() % 2 == 0) {
            throw new IllegalArgumentException("trajectory has " + trajectory.frames() + " frames; expected 2T+1");
        }
        checkCells(this.targets, "target");
        checkCells(this.defenderGoals, "defender goal");
        List<int[]> copy = new ArrayList<>();
        for (int[] g : Objects.requireNonNull(groups, "groups")) {
            checkCells(g, "group cell");
            copy.add(g.clone());
        }
        this.groups = List.copyOf(copy);
    }

    private void checkCells(int[] cells, String what) {
        for (int c : cells) {
            if (c < 0 || c >= map.cells()) {
                throw new IllegalArgumentException(what + " " + c + " is off the " + map.width() + " x " + map.height() + " map");
            }
        }
    }

    /**
     * The scene of a recorded run, groups included.
     *
     * @throws IllegalArgumentException if the run was not recorded ({@code Simulation.recording(true)})
     */
    public static RunScene of(RunResult result) {
        Objects.requireNonNull(result, "result");
        Trajectory tr = result.trajectory();
        if (tr == null) {
            throw new IllegalArgumentException("the run was not recorded; use Simulation.recording(true)");
        }
        Instance inst = result.instance();
        return new RunScene(inst.map(), inst.attackerTargets(), result.allocation().goals(), result.allocation().groups(), tr);
    }

    /**
     * The scene of a plan file read for {@code map}, checked against the rules first: the starts and
     * targets must make a valid instance (docs/model.md §2), the defenders' goals must be distinct passable cells,
     * configuration 0 must be the starts and every phase must obey docs/model.md §3 ({@link RunValidator}).
     * Attackers' targets are the first {@code attackers} entries of the goals line, the defenders' goals
     * the rest. {@code groups} are the cell groups to outline ({@link PlanFile#readGroups}), possibly
     * empty.
     *
     * @param name the plan's file name, used in messages
     * @throws InputException naming {@code name} and the line of the first problem
     */
    public static RunScene of(GridMap map, PlanFile.Plan plan, String name, List<int[]> groups) {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(plan, "plan");
        Objects.requireNonNull(name, "name");
        int m = plan.attackers();
        int n = plan.defenders();
        int[] starts = plan.starts();
        int[] goals = plan.goals();
        // Lines of the plan: 6 starts, 7 goals, 9 + k configuration k (PlanFile's layout).
        boolean[] used = new boolean[map.cells()];
        for (int i = 0; i < m + n; i++) {
            int c = starts[i];
            if (!map.isPassable(c)) {
                throw InputException.at(name, 6, 0, agent(i, m) + " starts on an obstacle at " + map.format(c));
            }
            if (used[c]) {
                throw InputException.at(name, 6, 0, agent(i, m) + " starts on " + map.format(c) + ", where another agent starts");
            }
            used[c] = true;
        }
        boolean[] isTarget = new boolean[map.cells()];
        for (int a = 0; a < m; a++) {
            int t = goals[a];
            if (!map.isPassable(t)) {
                throw InputException.at(name, 7, 0, "attacker " + a + "'s target " + map.format(t) + " is an obstacle");
            }
            if (isTarget[t]) {
                throw InputException.at(name, 7, 0, "attacker " + a + "'s target " + map.format(t) + " is another attacker's target too");
            }
            if (used[t]) {
                throw InputException.at(name, 7, 0, "attacker " + a + "'s target " + map.format(t) + " lies on a start cell");
            }
            isTarget[t] = true;
        }
        boolean[] isGoal = new boolean[map.cells()];
        for (int d = 0; d < n; d++) {
            int g = goals[m + d];
            if (!map.isPassable(g)) {
                throw InputException.at(name, 7, 0, "defender " + d + "'s goal " + map.format(g) + " is an obstacle");
            }
            if (isGoal[g]) {
                throw InputException.at(name, 7, 0, "defender " + d + "'s goal " + map.format(g) + " is another defender's goal too");
            }
            isGoal[g] = true;
        }
        int[] targets = java.util.Arrays.copyOfRange(goals, 0, m);
        int[] defenderGoals = java.util.Arrays.copyOfRange(goals, m, m + n);
        Instance instance = new Instance(map, java.util.Arrays.copyOfRange(starts, 0, m), targets,
                java.util.Arrays.copyOfRange(starts, m, m + n), plan.steps());
        Trajectory tr = plan.trajectory();
        int[] prev = tr.frame(0);
        for (int i = 0; i < m + n; i++) {
            if (prev[i] != starts[i]) {
                throw InputException.at(name, 9, 0, "configuration 0 puts " + agent(i, m) + " on " + map.format(prev[i])
                        + ", but it starts on " + map.format(starts[i]));
            }
        }
        RunValidator validator = new RunValidator(instance);
        List<String> problems = new ArrayList<>();
        for (int f = 1; f < tr.frames(); f++) {
            int[] next = tr.frame(f);
            validator.checkPhase(f, prev, next, problems);
            if (!problems.isEmpty()) {
                throw InputException.at(name, 9 + f, 0, "breaks the rules of docs/model.md §3: " + problems.get(0));
            }
            prev = next;
        }
        return new RunScene(map, targets, defenderGoals, groups, tr);
    }

    /** The scene of a plan without groups; see {@link #of(GridMap, PlanFile.Plan, String, List)}. */
    public static RunScene of(GridMap map, PlanFile.Plan plan, String name) {
        return of(map, plan, name, List.of());
    }

    private static String agent(int i, int m) {
        return i < m ? "attacker " + i : "defender " + (i - m);
    }

    public GridMap map() {
        return map;
    }

    public int attackers() {
        return attackers;
    }

    public int defenders() {
        return defenderGoals.length;
    }

    /** T, the number of steps of the run. */
    public int steps() {
        return trajectory.steps();
    }

    public Trajectory trajectory() {
        return trajectory;
    }

    public int target(int attacker) {
        return targets[attacker];
    }

    public int[] targets() {
        return targets.clone();
    }

    public int[] defenderGoals() {
        return defenderGoals.clone();
    }

    /** The groups to outline; the arrays are copies. */
    public List<int[]> groups() {
        List<int[]> out = new ArrayList<>(groups.size());
        for (int[] g : groups) {
            out.add(g.clone());
        }
        return out;
    }

    int groupCount() {
        return groups.size();
    }

    int[] groupView(int i) {
        return groups.get(i); // package-private: painters read without copying
    }

    /** Agent i's cell after step {@code step} (0 = start). */
    public int cell(int step, int agent) {
        return trajectory.cell(trajectory.frameAfterStep(checkStep(step)), agent);
    }

    /**
     * Whether attacker a has arrived by the end of {@code step}: it stands on its target then. Attackers
     * do not move in the defenders' phase and arrived ones stay (docs/model.md §3), so this is exactly "stood on
     * its target after some attackers' phase up to this step".
     */
    public boolean arrived(int step, int attacker) {
        if (attacker < 0 || attacker >= attackers) {
            throw new IndexOutOfBoundsException("attacker " + attacker + " of " + attackers);
        }
        return cell(step, attacker) == targets[attacker];
    }

    /** The running score: attackers arrived by the end of {@code step}. */
    public int arrivedBy(int step) {
        int k = 0;
        for (int a = 0; a < attackers; a++) {
            if (arrived(step, a)) {
                k++;
            }
        }
        return k;
    }

    /**
     * The steps an animation keeps: 0, every, 2 * every, ... and always the last step T.
     *
     * @throws IllegalArgumentException if {@code every < 1}
     */
    public int[] keptSteps(int every) {
        if (every < 1) {
            throw new IllegalArgumentException("every must be at least 1, got " + every);
        }
        int t = steps();
        int count = t / every + 1 + (t % every == 0 ? 0 : 1);
        int[] out = new int[count];
        for (int i = 0; i < count; i++) {
            out[i] = Math.min(t, i * every);
        }
        return out;
    }

    int checkStep(int step) {
        if (step < 0 || step > steps()) {
            throw new IllegalArgumentException("step " + step + " is outside 0.." + steps());
        }
        return step;
    }
}
