package org.areaprotection.move;

import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;

/**
 * Fast failure for searches that cannot succeed, so sealed-off agents cost O(1) per phase instead of a
 * search over their whole component.
 *
 * <ul>
 * <li><b>Failed-search cache.</b> Per team, a version counter is bumped whenever what blocks that
 *     team's planning changes: an opponent moved, or a team-mate settled on or left its goal. A search
 *     that failed stays failed while the version holds (team-mates are ignored in planning, so nothing
 *     else can open a way), and is not repeated.
 * <li><b>Component labels.</b> A failed search explores the start's whole component in vain. The wasted
 *     work is added up per team (this phase and the team's last); once it reaches the cost of one
 *     labelling (the map's cells), start and goal are first compared by the labels of the map with what
 *     blocks the team closed, recomputed only when the version changes. A failure the labels catch
 *     counts as the size of the start's component, the work it saved, so labels stay in use while
 *     failures go on and are dropped when they stop.
 * </ul>
 * Both answer exactly what a search would, so they change no move; {@link LraStarMover} can be built to
 * check that claim by searching anyway. The labels' arrays are borrowed from the map's pool on first use.
 */
final class BlockedComponents {
    private final GridMap map;
    private final MoverCells scratch;
    private final int attackers;
    private final long[] blockVersion = new long[2];
    private final long[] wastedThisPhase = new long[2];
    private final long[] wastedLastPhase = new long[2];
    private final long[] failedAtVersion; // agent -> its team's block version + 1 when its last search failed, else 0
    private int[] component;
    private int[] componentSize;
    private Team labelledTeam;
    private long labelledVersion = -1;

    BlockedComponents(GridMap map, MoverCells scratch, int attackers, int agents) {
        this.map = map;
        this.scratch = scratch;
        this.attackers = attackers;
        this.failedAtVersion = new long[agents];
    }

    /** Starts a phase of {@code team}: its wasted work moves to "last phase". */
    void startPhase(Team team) {
        int t = team.ordinal();
        wastedLastPhase[t] = wastedThisPhase[t];
        wastedThisPhase[t] = 0;
    }

    /** What blocks {@code team}'s planning has changed. */
    void changed(Team team) {
        blockVersion[team.ordinal()]++;
    }

    /** What blocks the planning of agent {@code agent}'s team has changed (a team-mate settled or left). */
    void changedForTeamOf(int agent) {
        blockVersion[agent < attackers ? 0 : 1]++;
    }

    /** Whether the agent's last search failed and nothing that blocked it has changed since. */
    boolean knownToFail(int agent, Team team) {
        return failedAtVersion[agent] == blockVersion[team.ordinal()] + 1;
    }

    /** Records a failed search that cost {@code work} expansions. */
    void failed(int agent, Team team, long work) {
        failedAtVersion[agent] = blockVersion[team.ordinal()] + 1;
        wastedThisPhase[team.ordinal()] += work;
    }

    /** Records a search that found a path. */
    void succeeded(int agent) {
        failedAtVersion[agent] = 0;
    }

    /** Forgets the agent's failed search (its goal changed). */
    void forget(int agent) {
        failedAtVersion[agent] = 0;
    }

    /**
     * True when failures have wasted a labelling's worth of work lately and the labels (of the map with
     * {@code closed} cells blocked, made or reused for the team's current version) put start and goal
     * apart; such a failure is recorded for the agent.
     */
    boolean apart(int agent, int start, int goal, Team team, Components.Closed closed) {
        int t = team.ordinal();
        if (wastedThisPhase[t] + wastedLastPhase[t] < map.cells()) {
            return false;
        }
        long version = blockVersion[t];
        if (labelledTeam != team || labelledVersion != version) {
            if (component == null) {
                scratch.ensureLabels(map.cells());
                component = scratch.component;
                componentSize = scratch.componentSize;
            }
            Components.label(map, closed, component, componentSize, scratch.bfsQueue);
            labelledTeam = team;
            labelledVersion = version;
        }
        int cg = component[goal];
        if (cg >= 0 && component[start] == cg) {
            return false;
        }
        failedAtVersion[agent] = version + 1;
        wastedThisPhase[t] += component[start] >= 0 ? componentSize[component[start]] : 1;
        return true;
    }
}
