package org.areaprotection.instance;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;

/**
 * Builds an {@link Instance} agent by agent in map coordinates (x = column, y = row, (0,0) top-left):
 * <pre>{@code
 * Instance inst = new InstanceBuilder(map).steps(150)
 *         .attacker(0, 0, 9, 4)   // starts at (0,0), aims at (9,4)
 *         .defender(5, 2)
 *         .build();
 * }</pre>
 * Attackers are numbered in the order they are added, and so are defenders. {@link #build} checks
 * every rule of docs/model.md §2 in the order the agents were added and reports the first broken one: a cell off
 * the map or on an obstacle, two agents starting on one cell, two attackers with one target, a start on
 * a target. Agents added by the file loaders of this package carry the place they were read from, and
 * then the problem is an {@link InputException} naming that file, line and column (and the line of the
 * other agent involved); agents added in code give an {@link IllegalArgumentException}.
 */
public final class InstanceBuilder {
    /** The default number of steps, the paper's T = 150. */
    public static final int DEFAULT_STEPS = 150;

    /** One agent as added; targetX/targetY unused for defenders; file null when added in code. */
    private record Agent(boolean attacker, int x, int y, int targetX, int targetY, String file, int line, int column,
            int targetColumn) {
    }

    private final GridMap map;
    private final List<Agent> agents = new ArrayList<>();
    private int attackers;
    private int steps = DEFAULT_STEPS;

    public InstanceBuilder(GridMap map) {
        this.map = Objects.requireNonNull(map, "map");
    }

    public GridMap map() {
        return map;
    }

    /** Sets the number of steps T (default {@value #DEFAULT_STEPS}). */
    public InstanceBuilder steps(int t) {
        if (t < 0) {
            throw new IllegalArgumentException("steps must not be negative, got " + t);
        }
        this.steps = t;
        return this;
    }

    /** Adds the next attacker: start (x, y), target (targetX, targetY). */
    public InstanceBuilder attacker(int x, int y, int targetX, int targetY) {
        return attacker(x, y, targetX, targetY, null, 0, 0, 0);
    }

    /** Adds the next defender, starting at (x, y). */
    public InstanceBuilder defender(int x, int y) {
        return defender(x, y, null, 0, 0);
    }

    /** Adds an attacker read from {@code file} at {@code line}; the columns are where start and target are written. */
    InstanceBuilder attacker(int x, int y, int targetX, int targetY, String file, int line, int column, int targetColumn) {
        agents.add(new Agent(true, x, y, targetX, targetY, file, line, column, targetColumn));
        attackers++;
        return this;
    }

    /** Adds a defender read from {@code file} at {@code line}, its start written at {@code column}. */
    InstanceBuilder defender(int x, int y, String file, int line, int column) {
        agents.add(new Agent(false, x, y, 0, 0, file, line, column, 0));
        return this;
    }

    public int attackers() {
        return attackers;
    }

    public int defenders() {
        return agents.size() - attackers;
    }

    /**
     * The instance. The builder can be used on afterwards (adding more agents and building again).
     *
     * @throws InputException           for the first broken rule, when the agent came from a file
     * @throws IllegalArgumentException for the first broken rule, when the agent was added in code
     */
    public Instance build() {
        int cells = map.cells();
        int[] startOwner = new int[cells];   // cell -> 1 + position in agents, 0 if free
        int[] targetOwner = new int[cells];
        int m = attackers;
        int[] aStarts = new int[m];
        int[] aTargets = new int[m];
        int[] dStarts = new int[agents.size() - m];
        int a = 0;
        int d = 0;
        for (int i = 0; i < agents.size(); i++) {
            Agent ag = agents.get(i);
            String who = ag.attacker ? "attacker " + a : "defender " + d;
            int s = cell(ag, ag.x, ag.y, ag.column, who + "'s start");
            if (startOwner[s] != 0) {
                throw problem(ag, ag.column, who + "'s start " + map.format(s) + " is also the start of "
                        + other(startOwner[s] - 1, ag));
            }
            if (targetOwner[s] != 0) {
                throw problem(ag, ag.column, who + "'s start " + map.format(s) + " lies on the target of "
                        + other(targetOwner[s] - 1, ag));
            }
            startOwner[s] = i + 1;
            if (ag.attacker) {
                int t = cell(ag, ag.targetX, ag.targetY, ag.targetColumn, who + "'s target");
                if (targetOwner[t] != 0) {
                    throw problem(ag, ag.targetColumn, who + "'s target " + map.format(t) + " is also the target of "
                            + other(targetOwner[t] - 1, ag) + " (targets must be distinct)");
                }
                if (startOwner[t] != 0) {
                    int o = startOwner[t] - 1;
                    throw problem(ag, ag.targetColumn, who + "'s target " + map.format(t) + " lies on the start of "
                            + (o == i ? "the same attacker" : other(o, ag)));
                }
                targetOwner[t] = i + 1;
                aStarts[a] = s;
                aTargets[a] = t;
                a++;
            } else {
                dStarts[d] = s;
                d++;
            }
        }
        return new Instance(map, aStarts, aTargets, dStarts, steps);
    }

    private int cell(Agent ag, int x, int y, int column, String what) {
        if (!map.inside(x, y)) {
            throw problem(ag, column, what + " (" + x + "," + y + ") is off the " + map.width() + " x " + map.height()
                    + " map (x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        int c = map.cell(x, y);
        if (!map.isPassable(c)) {
            throw problem(ag, column, what + " " + map.format(c) + " is an obstacle");
        }
        return c;
    }

    /** "attacker 3 (line 7)": the other agent of a conflict, by team index and, if read, line. */
    private String other(int position, Agent self) {
        Agent o = agents.get(position);
        int index = 0;
        for (int j = 0; j < position; j++) {
            if (agents.get(j).attacker == o.attacker) {
                index++;
            }
        }
        String name = (o.attacker ? "attacker " : "defender ") + index;
        if (o.file == null) {
            return name;
        }
        return name + " (" + (Objects.equals(o.file, self.file) ? "" : o.file + " ") + "line " + o.line + ")";
    }

    private RuntimeException problem(Agent ag, int column, String message) {
        if (ag.file == null) {
            return new IllegalArgumentException(message);
        }
        return InputException.at(ag.file, ag.line, column, message);
    }

    @Override
    public String toString() {
        return "InstanceBuilder[" + map.name() + ", " + attackers + " attackers, " + defenders() + " defenders, steps "
                + steps + "]";
    }
}
