package org.areaprotection.move;

import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;

/**
 * A model of movement for both teams of one run: the positions of every agent and the rule that moves
 * them, one team's phase at a time. Agent ids are attackers {@code 0..m-1}, then defenders. The
 * simulation plays a mover through this interface only, so another model can sit beside LRA*.
 *
 * <p>Not thread-safe: one mover per run. {@link #release} ends its use; afterwards only
 * {@link #cellOf}, {@link #copyCells}, {@link #goalOf}, {@link #searches} and {@link #expansions} may be
 * called, and they report this run's figures.
 */
public interface Mover {
    /**
     * The LRA* mover of docs/model.md §4 ({@link LraStarMover}).
     *
     * @param starts start cell per agent, attackers first; distinct passable cells
     * @param goals  initial goal per agent
     * @param rng    the run's movement generator (tie-breaks between claimants)
     * @throws IllegalArgumentException on bad starts, goals or team sizes
     */
    static Mover lraStar(GridMap map, int attackers, int[] starts, int[] goals, MoverSettings settings, SplittableRandom rng) {
        return new LraStarMover(map, attackers, starts, goals, settings, rng);
    }

    /**
     * Plays one phase: every agent of {@code team} that is not frozen may move one cell.
     *
     * @return the number of agents that moved
     */
    int movePhase(Team team);

    int cellOf(int agent);

    /** Copies every agent's cell into {@code out} (length at least agents). */
    void copyCells(int[] out);

    int goalOf(int agent);

    /** Gives an agent a new goal (a cell of the map); it heads there from its next phase. */
    void setGoal(int agent, int goal);

    /** Fixes an agent in place for the rest of the run (an arrived attacker). */
    void freeze(int agent);

    /**
     * The shortest-path distance from an agent's cell to its goal on the static map (agents ignored),
     * or {@link org.areaprotection.grid.DistanceFields#UNREACHABLE}.
     */
    int staticDistanceToGoal(int agent);

    /** Ends this mover's use, giving pooled buffers back to the map for the next run. Idempotent. */
    void release();

    /** Path searches run so far in this run, for benchmarks. */
    long searches();

    /** Search node expansions so far in this run, for benchmarks. */
    long expansions();
}
