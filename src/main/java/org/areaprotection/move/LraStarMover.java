package org.areaprotection.move;

import java.util.Objects;
import java.util.SplittableRandom;
import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;

/**
 * LRA* (local repair A*) for both teams of one run (docs/model.md §4), and the agents' positions it moves.
 *
 * <p>Each agent keeps a path to its goal, planned by {@link AStar} with static obstacles and the other
 * team's current cells blocked (its own team is ignored), guided by the run's {@link GoalHeuristic}. In
 * its team's phase an agent proposes the next cell of its path, replanning first if that cell holds an
 * opponent or the path is gone; with no path it waits. An agent that has not advanced for
 * {@code repairAfter} phases replans with the agents next to it (both teams) blocked too: the local
 * repair. The {@link ConflictResolver} then decides which proposals move; {@link BlockedComponents}
 * spares searches that cannot succeed.
 *
 * <p>Whether agents plan around team-mates standing on their own goals (settled) is
 * {@link MoverSettings#avoidSettled()}. docs/model.md §4 has agents ignore their own team when planning because
 * team-mates move and make way; a settled team-mate does not: an arrived attacker never moves again
 * (docs/model.md §3) and a defender on its goal stays until it is given a new one. Planning through them leaves
 * agents queueing behind them for good, and local repair, which blocks only the agents next to it, sends
 * them back and forth (on an open map with no defenders about a fifth of the attackers never arrive).
 *
 * <p>Cost: per phase O(agents) plus the searches. The per-cell arrays (occupants, settled cells, claims,
 * the codes A* reads (a repair's marks among them), A*'s records) are borrowed from the map's scratch pool and given back by
 * {@link #release}; nothing is allocated per step except when a path outgrows its buffer.
 *
 * <p>Not thread-safe: one mover per run.
 */
final class LraStarMover implements Mover {
    private static final int NO_CELL = MoverCells.NO_CELL;

    private final GridMap map;
    private final int attackers;
    private final int agents;
    private final int repairAfter;
    private final boolean avoidSettled;
    private final SplittableRandom rng;
    private final AStar astar;
    private final long expandedBefore; // the pooled A*'s count when this run began
    /** The per-cell arrays, borrowed from the map's scratch pool; null once given back. */
    private MoverCells scratch;
    private final GoalHeuristic heuristic;
    private final ConflictResolver resolver;
    private final BlockedComponents blocked;
    /** False only in tests: search even where the failure cache or the labels say no path exists. */
    private final boolean trustShortcuts;

    private final int[] cell;
    private final int[] occupant;  // cell -> agent standing there, or NO_CELL
    private final boolean[] settled; // cell -> holds an agent on its own goal
    private final byte[] planBlock; // cell -> what it blocks in A*: see MoverCells.planBlock
    private final int[] goal;
    private final boolean[] frozen;
    private final int[][] path;    // reversed: path[a][pathLen[a] - 1] is the next cell
    private final int[] pathLen;
    private final int[] stuck;     // phases without advancing
    private int[] spare = new int[16];
    private int phasesPlayed;
    private final SearchRequest request = new SearchRequest();
    private final Opponents opponents = new Opponents();
    /** What blocks a local repair: the opponents' cells (and settled ones) and the cells the repair marked (their codes' bit while it plans). */
    private final Components.Closed repairBlocked = c -> (scratch.planBlock[c] & (opponents.mask | MoverCells.MARKED)) != 0;

    private long searches;
    private long failedSearches;
    private long expansionsAtRelease;

    /**
     * @param starts   start cell per agent, attackers first; distinct passable cells
     * @param goals    initial goal per agent
     * @param settings how to play; see {@link MoverSettings}
     * @param rng      the run's movement generator (tie-breaks between claimants)
     */
    LraStarMover(GridMap map, int attackers, int[] starts, int[] goals, MoverSettings settings, SplittableRandom rng) {
        this(map, attackers, starts, goals, settings, rng, true);
    }

    /** @param trustShortcuts false to search even where the shortcuts say there is no path (tests) */
    LraStarMover(GridMap map, int attackers, int[] starts, int[] goals, MoverSettings settings, SplittableRandom rng,
            boolean trustShortcuts) {
        this.map = Objects.requireNonNull(map, "map");
        this.rng = Objects.requireNonNull(rng, "rng");
        Objects.requireNonNull(settings, "settings");
        Objects.requireNonNull(starts, "starts");
        Objects.requireNonNull(goals, "goals");
        if (starts.length != goals.length) {
            throw new IllegalArgumentException("starts and goals differ in length");
        }
        if (attackers < 0 || attackers > starts.length) {
            throw new IllegalArgumentException("attackers " + attackers + " out of 0.." + starts.length);
        }
        this.attackers = attackers;
        this.agents = starts.length;
        this.repairAfter = settings.repairAfter();
        this.avoidSettled = settings.avoidSettled();
        this.trustShortcuts = trustShortcuts;
        this.cell = starts.clone();
        this.goal = goals.clone();
        MoverCells s = MoverCells.take(map, cell, goal);
        this.scratch = s;
        this.occupant = s.occupant;
        this.settled = s.settled;
        this.planBlock = s.planBlock;
        for (int c : cell) {
            recode(c);
        }
        this.astar = s.astar;
        this.expandedBefore = astar.expanded();
        this.resolver = new ConflictResolver(agents, s.claim, s.phaseStamp);
        this.blocked = new BlockedComponents(map, s, attackers, agents);
        this.heuristic = GoalHeuristic.choose(map, settings, attackers, goal, cell, astar, occupant);
        this.frozen = new boolean[agents];
        this.path = new int[agents][16];
        this.pathLen = new int[agents];
        this.stuck = new int[agents];
    }

    /** True when A* reads a BFS field per goal (false: the team field and Manhattan, or lazy exact distances). */
    boolean usesFullFields() {
        return heuristic instanceof GoalHeuristic.ExactFields;
    }

    @Override
    public int staticDistanceToGoal(int agent) {
        requireLive();
        return heuristic.staticDistance(agent);
    }

    @Override
    public int cellOf(int agent) {
        return cell[agent];
    }

    @Override
    public void copyCells(int[] out) {
        System.arraycopy(cell, 0, out, 0, agents);
    }

    @Override
    public int goalOf(int agent) {
        return goal[agent];
    }

    /** Its path is dropped and replanned in its next phase. */
    @Override
    public void setGoal(int agent, int newGoal) {
        requireLive();
        if (newGoal < 0 || newGoal >= map.cells()) {
            throw new IllegalArgumentException("goal " + newGoal + " is off the map");
        }
        if (goal[agent] != newGoal) {
            goal[agent] = newGoal;
            setSettled(cell[agent], cell[agent] == newGoal, agent);
            heuristic.goalChanged(agent);
            blocked.forget(agent); // a search that failed towards the old goal says nothing about the new
            pathLen[agent] = 0;
            stuck[agent] = 0;
        }
    }

    @Override
    public void freeze(int agent) {
        requireLive();
        frozen[agent] = true;
        setSettled(cell[agent], true, agent);
        pathLen[agent] = 0;
    }

    /** Optional: a mover that is never released is simply collected, its arrays with it. */
    @Override
    public void release() {
        MoverCells s = scratch;
        if (s == null) {
            return;
        }
        expansionsAtRelease = expansions(); // the pooled A* goes on counting for the next run
        scratch = null;
        blocked.release();
        s.giveBack(map, cell, resolver.phaseStamp());
        heuristic.release(map);
    }

    private void requireLive() {
        if (scratch == null) {
            throw new IllegalStateException("the mover was released");
        }
    }

    @Override
    public long searches() {
        return searches;
    }

    @Override
    public long failedSearches() {
        return failedSearches;
    }

    @Override
    public long expansions() {
        return scratch == null ? expansionsAtRelease : astar.expanded() - expandedBefore;
    }

    @Override
    public int movePhase(Team team) {
        requireLive();
        if (++phasesPlayed > MoverCells.MAX_PHASES) {
            throw new IllegalStateException("a mover plays at most " + MoverCells.MAX_PHASES + " phases (its stamps restart between runs only)");
        }
        resolver.begin();
        blocked.startPhase(team);
        int lo = team == Team.ATTACKERS ? 0 : attackers;
        int hi = team == Team.ATTACKERS ? attackers : agents;
        opponents.of(team);
        for (int a = lo; a < hi; a++) {
            if (frozen[a]) {
                continue;
            }
            if (cell[a] == goal[a]) {
                pathLen[a] = 0;
                stuck[a] = 0;
                continue;
            }
            if (pathLen[a] == 0 && blocked.knownToFail(a, team) && (trustShortcuts || !searchFinds(a, false))) {
                stuck[a]++; // still no way: nothing that blocked it has moved
                continue;
            }
            if (stuck[a] >= repairAfter) {
                stuck[a] = 0;
                repair(a, team);
            }
            int next = pathLen[a] > 0 ? path[a][pathLen[a] - 1] : NO_CELL;
            if (next == NO_CELL || opponents.closed(next)) {
                plan(a, team, false);
                next = pathLen[a] > 0 ? path[a][pathLen[a] - 1] : NO_CELL;
            }
            if (next == NO_CELL) {
                stuck[a]++;
            } else {
                resolver.propose(a, next);
            }
        }
        return apply(team);
    }

    /** Replanning with the opponents blocked (and, in a repair, the marked cells). Leaves pathLen 0 when there is no path. */
    private void plan(int a, Team team, boolean repair) {
        int start = cell[a];
        pathLen[a] = 0;
        boolean known = !repair && blocked.knownToFail(a, team);
        if (known || blocked.certified(a, start, goal[a], team, opponents, repair ? repairBlocked : null)
                || blocked.apart(a, start, goal[a], team)) {
            if (!trustShortcuts) {
                searchFinds(a, repair); // a path found here would change the moves: what the tests look for
            }
            return;
        }
        searches++;
        long before = astar.expanded();
        int len = search(a, repair);
        if (len < 0) {
            failedSearches++;
            if (!repair) {
                blocked.failed(a, team, astar.expanded() - before);
            }
            blocked.certify(a, repair, start, goal[a], astar, astar.expanded() - before);
            return;
        }
        blocked.succeeded(a);
        pathLen[a] = len;
    }

    /** Searches for the agent's path into its buffer (grown when too short); its length, or -1. */
    private int search(int a, boolean repair) {
        int mask = (a < attackers ? MoverCells.BLOCKS_ATTACKERS : MoverCells.BLOCKS_DEFENDERS) | (repair ? MoverCells.MARKED : 0);
        request.between(cell[a], goal[a]).blockingCoded(planBlock, mask); // the opponents, settled cells, the repair's marks
        heuristic.aim(request, a);
        int len = astar.search(request, path[a]);
        if (len > path[a].length) {
            path[a] = new int[Math.max(len, path[a].length * 2)];
            len = astar.search(request, path[a]);
        }
        return len;
    }

    /** A search the shortcuts were sure would fail, run anyway without bookkeeping (tests only). */
    private boolean searchFinds(int a, boolean repair) {
        int len = search(a, repair);
        if (len >= 0) {
            pathLen[a] = len;
        }
        return len >= 0;
    }

    /** Local repair: replan with every agent next to {@code a} blocked; keeps the old path if that fails. */
    private void repair(int a, Team team) {
        scratch.markOccupiedAround(cell[a], map);
        // plan into the spare buffer; the loser of the two becomes the next spare, so no allocation
        int[] saved = path[a];
        int savedLen = pathLen[a];
        if (spare.length < saved.length) {
            spare = new int[saved.length];
        }
        path[a] = spare;
        plan(a, team, true);
        scratch.clearMarks();
        if (pathLen[a] == 0) {
            spare = path[a];
            path[a] = saved;
            pathLen[a] = savedLen;
        } else {
            spare = saved;
        }
    }

    /**
     * Marks a cell settled or not, telling the owner team's shortcuts when that changes, and sets its code
     * for A* (its occupant may just have changed too).
     */
    private void setSettled(int c, boolean on, int agent) {
        if (settled[c] != on) {
            settled[c] = on;
            blocked.changedForTeamOf(agent);
        }
        recode(c);
    }

    /**
     * Sets cell {@code c}'s code for A* from its occupant and settled flag (what {@link Opponents} says,
     * per team), keeping a repair's mark: a team's opponent there blocks it, a settled cell (with
     * avoidSettled) blocks both.
     */
    private void recode(int c) {
        int o = occupant[c];
        int code = planBlock[c] & MoverCells.MARKED;
        if (o != NO_CELL) {
            code |= o < attackers ? MoverCells.BLOCKS_DEFENDERS : MoverCells.BLOCKS_ATTACKERS;
        }
        if (avoidSettled && settled[c]) {
            code |= MoverCells.BLOCKS_ATTACKERS | MoverCells.BLOCKS_DEFENDERS;
        }
        planBlock[c] = (byte) code;
    }

    /** Resolves the phase's proposals and moves the agents that may. */
    private int apply(Team team) {
        int kept = resolver.resolve(rng, occupant);
        for (int i = 0; i < resolver.losers(); i++) {
            stuck[resolver.loser(i)]++;
        }
        for (int i = 0; i < kept; i++) {
            int a = resolver.kept(i);
            if (resolver.moves(a)) {
                occupant[cell[a]] = NO_CELL;
                setSettled(cell[a], false, a);
            }
        }
        int moved = 0;
        for (int i = 0; i < kept; i++) {
            int a = resolver.kept(i);
            if (resolver.moves(a)) {
                cell[a] = resolver.wanted(a);
                occupant[cell[a]] = a;
                setSettled(cell[a], cell[a] == goal[a], a);
                pathLen[a]--;
                stuck[a] = 0;
                moved++;
            } else {
                stuck[a]++;
            }
        }
        if (moved > 0) {
            blocked.changed(team.opponent());
        }
        return moved;
    }

    /**
     * What blocks the moving team's planning besides the map: the opponents' cells and, with avoidSettled,
     * settled cells, read from the cells' codes. One instance, retargeted per phase,
     * so the labelling's filter costs no allocation.
     */
    private final class Opponents implements Components.Closed {
        int mask; // the moving team's bit of the cells' codes

        void of(Team team) {
            mask = team == Team.ATTACKERS ? MoverCells.BLOCKS_ATTACKERS : MoverCells.BLOCKS_DEFENDERS;
        }

        @Override
        public boolean closed(int c) {
            return (planBlock[c] & mask) != 0; // recode keeps it: an opponent there, or (avoidSettled) a settled cell
        }
    }
}
