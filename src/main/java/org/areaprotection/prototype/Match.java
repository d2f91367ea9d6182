package org.areaprotection.prototype;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.sim.Instance;

/**
 * One run's agents as the prototype keeps them: cells, destinations, remembered paths, each agent's own
 * {@code Random(100)}, and each team's list order (row-major order of the start cells, the order the
 * prototype finds agents on its grid; GRD shuffles the defenders' list for good).
 *
 * <p>{@link #move} is the prototype's {@code Agent.makeMove}: an agent on its destination never moves
 * again; otherwise it keeps its path unless the path is used up or its next cell is occupied, in which
 * case it plans again; then it takes the path's first cell (moves are applied at once, so the next agent
 * sees them).
 */
final class Match {
    final Instance instance;
    final int attackers;
    final int agents;
    final Board board;
    final Search search;
    final int[] cell;
    /** Destination per agent, -1 while a defender has none. */
    final int[] goal;
    final int[] attackerOrder;
    /** Agent numbers of the defenders in the prototype's list order. */
    int[] defenderOrder;
    private final JavaRandom[] agentRandom;
    private final int[][] path;
    private final int[] pathPos;
    private final int[] pathLen;
    /** What the prototype itself would have done differently (a crash, an exit), in words. */
    final List<String> failures = new ArrayList<>();
    /** SIM only: how the tied most-used cells are chosen (the prototype: by its hash-map order). */
    PathFrequency.TieBreak tieBreak = PathFrequency.FIRST_REACHED;
    /** SIM only: the number of candidates at each tied decision, in order. */
    final List<Integer> tieSizes = new ArrayList<>();

    /** @param shortcuts whether searches may skip draws by count (exact either way; false for tests) */
    Match(Instance instance, StaticGrid grid, boolean shortcuts) {
        this.instance = instance;
        this.attackers = instance.attackers();
        this.agents = instance.agents();
        this.cell = instance.starts();
        this.board = new Board(grid, attackers, cell, shortcuts);
        this.search = new Search(board, shortcuts);
        this.goal = new int[agents];
        Arrays.fill(goal, -1);
        this.agentRandom = new JavaRandom[agents];
        this.path = new int[agents][];
        this.pathPos = new int[agents];
        this.pathLen = new int[agents];
        for (int a = 0; a < agents; a++) {
            agentRandom[a] = new JavaRandom(100);
            path[a] = new int[16];
        }
        this.attackerOrder = listOrder(0, attackers);
        this.defenderOrder = listOrder(attackers, agents);
        for (int a = 0; a < attackers; a++) {
            setGoal(a, instance.attackerTarget(a));
        }
    }

    private int[] listOrder(int from, int to) {
        Integer[] order = new Integer[to - from];
        for (int i = 0; i < order.length; i++) {
            order[i] = from + i;
        }
        Arrays.sort(order, (p, q) -> Integer.compare(cell[p], cell[q]));
        int[] out = new int[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = order[i];
        }
        return out;
    }

    int defenders() {
        return agents - attackers;
    }

    /** The prototype's {@code setTargetLocation}: the cell becomes (for good) some agent's destination. */
    void setGoal(int agent, int target) {
        goal[agent] = target;
        board.markDestination(target);
        pathLen[agent] = 0;
        pathPos[agent] = 0;
    }

    boolean atGoal(int agent) {
        return cell[agent] == goal[agent];
    }

    /** Moves every agent of a list, one at a time. */
    void moveAll(int[] order) {
        for (int a : order) {
            move(a);
        }
    }

    void move(int a) {
        if (goal[a] < 0 || cell[a] == goal[a]) {
            // a defender without a destination would crash the prototype; here it stays
            return;
        }
        if (pathPos[a] == pathLen[a] || board.occupant[path[a][pathPos[a]]] != Board.EMPTY) {
            path[a] = search.plan(a, cell[a], goal[a], agentRandom[a], path[a]);
            pathPos[a] = 0;
            pathLen[a] = search.length;
        }
        int next = path[a][pathPos[a]++];
        if (next != cell[a]) {
            if (board.occupant[next] != Board.EMPTY || !board.grid.map.adjacent(next, cell[a])) {
                throw new IllegalStateException("prototype model: agent " + a + " made an invalid move from "
                        + board.grid.map.format(cell[a]) + " to " + board.grid.map.format(next));
            }
            board.occupant[cell[a]] = Board.EMPTY;
            board.occupant[next] = a;
            cell[a] = next;
        }
    }
}
