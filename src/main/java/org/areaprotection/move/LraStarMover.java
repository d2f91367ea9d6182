package org.areaprotection.move;

import java.util.Arrays;
import java.util.Objects;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.LazyDistances;

/**
 * LRA* (local repair A*) for both teams of one run (docs/model.md §4), and the agents' positions it moves.
 *
 * <p>Each agent keeps a path to its goal, planned by {@link AStar} with static obstacles and the other
 * team's current cells blocked (its own team is ignored). In its team's phase an agent proposes the next
 * cell of its path, replanning first if that cell holds an opponent or the path is gone; with no path it
 * waits. An agent that has not advanced for {@code repairAfter} phases replans with the agents next to it
 * (both teams) blocked too: the local repair. Proposals are then resolved against the three rules:
 * a cell is entered only if empty or being left, no swaps, no two agents into one cell. Trains and
 * rotations of three or more agents move; contested cells go to the first claimant in an order drawn
 * from the run's generator.
 *
 * <p>Cost: per phase O(agents) plus the searches, whose buffers are allocated once. A search that fails
 * is not repeated until some opponent has moved (nothing else can open a way, since team-mates are
 * ignored in planning). When failed searches pile up in a team's phases (agents sealed off), later
 * searches first compare component labels of the map with the opponents blocked (one O(cells)
 * labelling, redone only after the opponents moved) and fail in O(1) when start and goal are apart.
 * Nothing is allocated per step except when a path outgrows its buffer.
 *
 * <p>Not thread-safe: one mover per run.
 */
public final class LraStarMover {
    private static final int NO_CELL = -1;
    /*
     * Fast failure. A failed search explores the start's whole component in vain. The mover adds up that
     * wasted work per team (this phase and the team's last); once it reaches the cost of one labelling
     * (the map's cells), start and goal are first compared by component labels, recomputed only when what
     * blocks the team changes. A failure the labels catch counts as the size of the start's component,
     * the work it saved, so labels stay in use while failures go on and are dropped when they stop.
     */

    private final GridMap map;
    private final DistanceFields fields;
    private final int attackers;
    private final int agents;
    private final int repairAfter;
    private final SplittableRandom rng;
    private final AStar astar;
    private final long expandedBefore; // the pooled A*'s count when this run began
    /** The per-cell arrays, borrowed from the map's scratch pool; null once given back. */
    private MoverCells scratch;

    private final int[] cell;
    private final int[] occupant;
    private final int[] goal;
    private final boolean[] frozen;
    private final int[][] path;
    private final int[] pathLen;
    private final int[] stuck;

    // per-phase scratch, sized once
    private final int[] proposers;
    private final int[] want;
    private final int[] claim;       // cell -> phase id of its claim
    private final int[] keptMark;    // agent -> phase id when its proposal survived the claims
    private final int[] visitMark;   // agent -> phase id when put on a resolution chain
    private final int[] doneMark;    // agent -> phase id when its move was decided
    private final int[] chainPos;
    private final boolean[] moves;
    private final int[] chain;
    private final int[] repairMark;  // cell -> repair stamp
    private int repairStamp;
    private int phaseId;

    // fast failure: component labels of (passable minus opponents of the labelled team), made on first use
    private int[] component;
    private int[] bfsQueue;
    private Team labelledTeam;
    private long labelledVersion = -1;
    /**
     * Per team, a counter bumped whenever what blocks that team's planning changes: an opponent moved, or
     * a team-mate settled on or left its goal. A failed search and a labelling stay valid while it holds.
     */
    private final long[] blockVersion = new long[2];
    private final long[] wastedThisPhase = new long[2];
    private final long[] wastedLastPhase = new long[2];
    private int[] componentSize;
    private final long[] failedAtVersion; // agent -> its team's block version + 1 when its last search failed, else 0

    private long searches;

    /**
     * Whether agents plan around team-mates that stand on their own goals (settled). docs/model.md §4 has agents
     * ignore their own team when planning because team-mates move and make way; a settled team-mate does
     * not: an arrived attacker never moves again (docs/model.md §3) and a defender on its goal stays until it is
     * given a new one. Planning through them leaves agents queueing behind them for good, and local
     * repair, which blocks only the agents next to it, sends them back and forth (on an open map with no
     * defenders about a fifth of the attackers never arrive). {@code move.avoidSettled=false} restores
     * the literal reading.
     */
    private final boolean avoidSettled;
    private final boolean[] settled;

    /**
     * A*'s heuristic. Runs whose goals fit (distinct goals times cells at most the field budget, by
     * default {@link #EXACT_FIELD_BUDGET}) read the exact distance from the map's BFS field per goal.
     * Larger runs, decided from the instance alone, use one of two:
     * <ul>
     * <li>by default the larger of the Manhattan distance and the distance to the nearest goal of the
     *     team (one field per team): cheap, and robust in dense crowds on long trips;
     * <li>with {@code lazyExact}, the same exact distances as the fields, from {@link LazyDistances}
     *     (computed only where A* asks, within {@link #LAZY_BUDGET}, kept in the map's scratch pool so
     *     later runs reuse what it learnt). Results are then those of the fields whatever the budget;
     *     the reverse searches can cost more than the moves when crowds are dense and trips long.
     * </ul>
     */
    private final boolean fullFields;
    private LazyDistances lazy;
    private final int[] goalSlot; // agent -> slot of its goal in lazy, -1 until asked
    private final int[][] teamFields = new int[2][];

    /** Distinct goals times map cells up to which a BFS field per goal is kept (256 MB of ints). */
    public static final long EXACT_FIELD_BUDGET = 1L << 26;
    /** Storage, in ints, of the lazily computed distances of one mover (256 MB). */
    public static final long LAZY_BUDGET = 1L << 26;

    /**
     * @param starts       start cell per agent, attackers first; distinct passable cells
     * @param goals        initial goal per agent
     * @param repairAfter  phases without advancing before a local repair (at least 1)
     * @param rng          the run's movement generator (tie-breaks between claimants)
     */
    public LraStarMover(GridMap map, int attackers, int[] starts, int[] goals, int repairAfter, SplittableRandom rng) {
        this(map, attackers, starts, goals, repairAfter, true, rng);
    }

    /**
     * @param avoidSettled whether agents plan around team-mates standing on their goals (see the field)
     */
    public LraStarMover(GridMap map, int attackers, int[] starts, int[] goals, int repairAfter, boolean avoidSettled,
            SplittableRandom rng) {
        this(map, attackers, starts, goals, repairAfter, avoidSettled, EXACT_FIELD_BUDGET, false, rng);
    }

    /**
     * @param fieldBudget distinct goals times map cells up to which A* reads a BFS field per goal
     * @param lazyExact   whether runs above the budget still use the exact distance, computed lazily (then
     *     the budget changes only memory and speed, never the moves), instead of the team field and
     *     Manhattan distance
     */
    public LraStarMover(GridMap map, int attackers, int[] starts, int[] goals, int repairAfter, boolean avoidSettled,
            long fieldBudget, boolean lazyExact, SplittableRandom rng) {
        this.map = Objects.requireNonNull(map, "map");
        this.rng = Objects.requireNonNull(rng, "rng");
        Objects.requireNonNull(starts, "starts");
        Objects.requireNonNull(goals, "goals");
        if (starts.length != goals.length) {
            throw new IllegalArgumentException("starts and goals differ in length");
        }
        if (attackers < 0 || attackers > starts.length) {
            throw new IllegalArgumentException("attackers " + attackers + " out of 0.." + starts.length);
        }
        if (repairAfter < 1) {
            throw new IllegalArgumentException("repairAfter must be at least 1, got " + repairAfter);
        }
        this.fields = map.distances();
        this.attackers = attackers;
        this.agents = starts.length;
        this.repairAfter = repairAfter;
        this.scratch = map.scratch().take(MoverCells.class, () -> new MoverCells(map));
        scratch.prepareStamps();
        this.phaseId = scratch.phaseStamp;
        this.repairStamp = scratch.repairStamp;
        this.astar = scratch.astar;
        this.expandedBefore = astar.expanded();
        this.cell = starts.clone();
        this.goal = goals.clone();
        this.occupant = scratch.occupant;
        for (int a = 0; a < agents; a++) {
            int c = cell[a];
            if (c < 0 || c >= map.cells() || !map.isPassable(c)) {
                throw new IllegalArgumentException("agent " + a + " starts on a blocked or off-map cell " + c);
            }
            if (occupant[c] != NO_CELL) {
                throw new IllegalArgumentException("agents " + occupant[c] + " and " + a + " share cell " + map.format(c));
            }
            occupant[c] = a;
        }
        this.frozen = new boolean[agents];
        this.path = new int[agents][16];
        this.pathLen = new int[agents];
        this.stuck = new int[agents];
        this.proposers = new int[agents];
        this.want = new int[agents];
        this.claim = scratch.claim;
        this.keptMark = new int[agents];
        this.visitMark = new int[agents];
        this.doneMark = new int[agents];
        this.chainPos = new int[agents];
        this.moves = new boolean[agents];
        this.chain = new int[agents + 1];
        this.repairMark = scratch.repairMark;
        this.failedAtVersion = new long[agents];
        this.avoidSettled = avoidSettled;
        this.settled = scratch.settled;
        for (int a = 0; a < agents; a++) {
            settled[cell[a]] = cell[a] == goal[a];
        }

        if (fieldBudget < 0) {
            throw new IllegalArgumentException("fieldBudget must not be negative, got " + fieldBudget);
        }
        this.fullFields = fitsFields(map, distinct(goals), fieldBudget);
        this.goalSlot = new int[agents];
        if (!fullFields && lazyExact) {
            Arrays.fill(goalSlot, -1);
            this.lazy = map.scratch().take(LazyDistances.class, () -> new LazyDistances(map, LAZY_BUDGET));
        }
    }

    private static int distinct(int[] cells) {
        int[] sorted = cells.clone();
        Arrays.sort(sorted);
        int n = 0;
        for (int i = 0; i < sorted.length; i++) {
            if (i == 0 || sorted[i] != sorted[i - 1]) {
                n++;
            }
        }
        return n;
    }

    /**
     * The shortest-path distance from an agent's cell to its goal on the static map (agents ignored), or
     * {@link DistanceFields#UNREACHABLE}: the exact distance A* uses as its heuristic, so runs too large
     * for a field per goal never compute one.
     */
    public int staticDistanceToGoal(int agent) {
        requireLive();
        int from = cell[agent];
        if (fullFields) {
            return fields.to(goal[agent])[from];
        }
        if (lazy != null) {
            return lazy.distance(slotOf(agent), from);
        }
        int[] h = teamField(agent < attackers ? Team.ATTACKERS : Team.DEFENDERS);
        // an empty output buffer: A* then reports the length without writing the path
        int len = astar.search(from, goal[agent], h, true, null, -1, occupant, 0, 0, null, 0, null, NO_PATH_BUFFER);
        return len < 0 ? DistanceFields.UNREACHABLE : len;
    }

    private static final int[] NO_PATH_BUFFER = new int[0];

    /** Distances to the nearest goal of the team's agents, recomputed when a goal changes. */
    private int[] teamField(Team team) {
        int t = team.ordinal();
        if (teamFields[t] == null) {
            int lo = team == Team.ATTACKERS ? 0 : attackers;
            int hi = team == Team.ATTACKERS ? attackers : agents;
            teamFields[t] = fields.toNearest(Arrays.copyOfRange(goal, lo, hi));
        }
        return teamFields[t];
    }

    /** The agent's goal's slot in the lazy distances, its current cell steering their search. */
    private int slotOf(int agent) {
        int s = goalSlot[agent];
        if (s < 0) {
            s = lazy.slot(goal[agent], cell[agent]);
            goalSlot[agent] = s;
        }
        return s;
    }

    /**
     * Whether a run with {@code distinctGoals} goals on {@code map} keeps one BFS distance field per goal
     * (goals times cells at most {@link #EXACT_FIELD_BUDGET}).
     */
    public static boolean usesFullFields(GridMap map, int distinctGoals) {
        return fitsFields(map, distinctGoals, EXACT_FIELD_BUDGET);
    }

    private static boolean fitsFields(GridMap map, int distinctGoals, long budget) {
        return (long) distinctGoals * map.cells() <= budget;
    }

    /** True when A* reads a BFS field per goal (false: the team field and Manhattan, or lazy exact distances). */
    public boolean usesFullFields() {
        return fullFields;
    }

    public int cellOf(int agent) {
        return cell[agent];
    }

    /** Copies every agent's cell into {@code out} (length at least agents). */
    public void copyCells(int[] out) {
        System.arraycopy(cell, 0, out, 0, agents);
    }

    public int goalOf(int agent) {
        return goal[agent];
    }

    /** Gives an agent a new goal; its path is dropped and replanned in its next phase. */
    public void setGoal(int agent, int newGoal) {
        requireLive();
        if (newGoal < 0 || newGoal >= map.cells()) {
            throw new IllegalArgumentException("goal " + newGoal + " is off the map");
        }
        if (goal[agent] != newGoal) {
            goal[agent] = newGoal;
            setSettled(cell[agent], cell[agent] == newGoal, agent);
            if (lazy != null) {
                goalSlot[agent] = -1;
            }
            teamFields[agent < attackers ? 0 : 1] = null;
            pathLen[agent] = 0;
            stuck[agent] = 0;
        }
    }

    /** Fixes an agent in place for the rest of the run (an arrived attacker). */
    public void freeze(int agent) {
        requireLive();
        frozen[agent] = true;
        setSettled(cell[agent], true, agent);
        pathLen[agent] = 0;
    }

    /**
     * Ends this mover's use: its per-cell arrays go back to the map's scratch pool for the next run, so a
     * run on a large map does not allocate them again. Optional (a mover that is never released is simply
     * collected); after it, only the read-only accessors may be called. Idempotent.
     */
    public void release() {
        MoverCells s = scratch;
        if (s == null) {
            return;
        }
        scratch = null;
        for (int a = 0; a < agents; a++) {
            occupant[cell[a]] = NO_CELL;
            settled[cell[a]] = false; // only agents' cells are ever settled
        }
        s.phaseStamp = phaseId;
        s.repairStamp = repairStamp;
        map.scratch().give(s);
        if (lazy != null) {
            map.scratch().give(lazy); // what it learnt is exact, so the next run may start from it
            lazy = null;
        }
    }

    private void requireLive() {
        if (scratch == null) {
            throw new IllegalStateException("the mover was released");
        }
    }

    /** Number of A* searches run, for benchmarks. */
    public long searches() {
        return searches;
    }

    /** Number of A* node expansions, for benchmarks. */
    public long expansions() {
        return astar.expanded() - expandedBefore;
    }

    /**
     * Plays one phase: every agent of {@code team} that is not frozen may move one cell.
     *
     * @return the number of agents that moved
     */
    public int movePhase(Team team) {
        requireLive();
        phaseId++;
        wastedLastPhase[team.ordinal()] = wastedThisPhase[team.ordinal()];
        wastedThisPhase[team.ordinal()] = 0;
        int lo = team == Team.ATTACKERS ? 0 : attackers;
        int hi = team == Team.ATTACKERS ? attackers : agents;
        int opLo = team == Team.ATTACKERS ? attackers : 0;
        int opHi = team == Team.ATTACKERS ? agents : attackers;
        boolean fixedTeam = avoidSettled;
        int np = 0;
        for (int a = lo; a < hi; a++) {
            if (frozen[a]) {
                continue;
            }
            if (cell[a] == goal[a]) {
                pathLen[a] = 0;
                stuck[a] = 0;
                continue;
            }
            if (pathLen[a] == 0 && failedAtVersion[a] == blockVersion[team.ordinal()] + 1) {
                stuck[a]++; // still no way: nothing that blocked it has moved
                continue;
            }
            if (stuck[a] >= repairAfter) {
                stuck[a] = 0;
                repair(a, team, opLo, opHi);
            }
            int next = pathLen[a] > 0 ? path[a][pathLen[a] - 1] : NO_CELL;
            if (next == NO_CELL || isOpponent(occupant[next], opLo, opHi) || (fixedTeam && settled[next])) {
                plan(a, team, opLo, opHi, false);
                next = pathLen[a] > 0 ? path[a][pathLen[a] - 1] : NO_CELL;
            }
            if (next == NO_CELL) {
                stuck[a]++;
            } else {
                want[a] = next;
                proposers[np++] = a;
            }
        }
        return resolveAndApply(team, np);
    }

    private static boolean isOpponent(int o, int opLo, int opHi) {
        return o >= opLo && o < opHi;
    }

    /** Ordinary replanning: opponents blocked. Leaves pathLen 0 when there is no path. */
    private void plan(int a, Team team, int opLo, int opHi, boolean repair) {
        int start = cell[a];
        int g = goal[a];
        pathLen[a] = 0;
        long opponentsVersion = blockVersion[team.ordinal()];
        if (!repair && failedAtVersion[a] == opponentsVersion + 1) {
            return; // nothing that blocked it has moved since its last failed search
        }
        int t = team.ordinal();
        if (wastedThisPhase[t] + wastedLastPhase[t] >= map.cells() && apart(start, g, team, opLo, opHi)) {
            failedAtVersion[a] = opponentsVersion + 1;
            wastedThisPhase[t] += component[start] >= 0 ? componentSize[component[start]] : 1;
            return;
        }
        boolean teamMode = !fullFields && lazy == null;
        int[] field = fullFields ? fields.to(g) : teamMode ? teamField(team) : null;
        int slot = lazy != null ? slotOf(a) : -1;
        int stamp = repair ? repairStamp : 0;
        int[] extra = repair ? repairMark : null;
        searches++;
        long before = astar.expanded();
        boolean[] fixed = avoidSettled ? settled : null;
        int len = astar.search(start, g, field, teamMode, lazy, slot, occupant, opLo, opHi, extra, stamp, fixed, path[a]);
        if (len > path[a].length) {
            path[a] = new int[Math.max(len, path[a].length * 2)];
            len = astar.search(start, g, field, teamMode, lazy, slot, occupant, opLo, opHi, extra, stamp, fixed, path[a]);
        }
        if (len < 0) {
            if (!repair) {
                failedAtVersion[a] = opponentsVersion + 1;
                wastedThisPhase[t] += astar.expanded() - before;
            }
            return;
        }
        failedAtVersion[a] = 0;
        pathLen[a] = len;
    }

    /** Local repair: replan with every agent next to {@code a} blocked; keeps the old path if that fails. */
    private void repair(int a, Team team, int opLo, int opHi) {
        repairStamp++;
        int c = cell[a];
        int w = map.width();
        int x = c % w;
        markIfOccupied(c - w, c >= w);
        markIfOccupied(c - 1, x > 0);
        markIfOccupied(c + 1, x < w - 1);
        markIfOccupied(c + w, c + w < map.cells());
        // plan into the spare buffer; the loser of the two becomes the next spare, so no allocation
        int[] saved = path[a];
        int savedLen = pathLen[a];
        if (spare.length < saved.length) {
            spare = new int[saved.length];
        }
        path[a] = spare;
        plan(a, team, opLo, opHi, true);
        if (pathLen[a] == 0) {
            spare = path[a];
            path[a] = saved;
            pathLen[a] = savedLen;
        } else {
            spare = saved;
        }
    }

    private int[] spare = new int[16];

    private void markIfOccupied(int c, boolean inside) {
        if (inside && occupant[c] != NO_CELL) {
            repairMark[c] = repairStamp;
        }
    }

    /**
     * True when start and goal lie in different components of the map with the opponents blocked. The
     * labelling is reused until the opponents move again.
     */
    private boolean apart(int start, int g, Team team, int opLo, int opHi) {
        long version = blockVersion[team.ordinal()];
        if (labelledTeam != team || labelledVersion != version) {
            label(opLo, opHi);
            labelledTeam = team;
            labelledVersion = version;
        }
        int cg = component[g];
        return cg < 0 || component[start] != cg;
    }

    /** Marks a cell settled or not, bumping the owner team's block version when that changes. */
    private void setSettled(int c, boolean on, int agent) {
        if (settled[c] != on) {
            settled[c] = on;
            blockVersion[agent < attackers ? 0 : 1]++;
        }
    }

    private void label(int opLo, int opHi) {
        if (component == null) {
            scratch.ensureLabels(map.cells());
            component = scratch.component;
            componentSize = scratch.componentSize;
            bfsQueue = scratch.bfsQueue;
        }
        Arrays.fill(component, -1);
        int w = map.width();
        int cells = map.cells();
        int next = 0;
        for (int s = 0; s < cells; s++) {
            if (component[s] >= 0 || !open(s, opLo, opHi)) {
                continue;
            }
            int id = next++;
            int head = 0;
            int tail = 0;
            component[s] = id;
            bfsQueue[tail++] = s;
            while (head < tail) {
                int c = bfsQueue[head++];
                int x = c % w;
                if (c >= w) {
                    tail = visit(c - w, id, tail, opLo, opHi);
                }
                if (x > 0) {
                    tail = visit(c - 1, id, tail, opLo, opHi);
                }
                if (x < w - 1) {
                    tail = visit(c + 1, id, tail, opLo, opHi);
                }
                if (c + w < cells) {
                    tail = visit(c + w, id, tail, opLo, opHi);
                }
            }
            componentSize[id] = tail;
        }
    }

    /** Whether planning may pass the cell: passable, no opponent, and not a settled team-mate's. */
    private boolean open(int c, int opLo, int opHi) {
        return map.isPassable(c) && !isOpponent(occupant[c], opLo, opHi) && !(avoidSettled && settled[c]);
    }

    private int visit(int c, int id, int tail, int opLo, int opHi) {
        if (component[c] < 0 && open(c, opLo, opHi)) {
            component[c] = id;
            bfsQueue[tail++] = c;
        }
        return tail;
    }

    private int resolveAndApply(Team team, int np) {
        // Random claim order: the first claimant of a cell keeps its proposal.
        for (int i = np - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = proposers[i];
            proposers[i] = proposers[j];
            proposers[j] = t;
        }
        int kept = 0;
        for (int i = 0; i < np; i++) {
            int a = proposers[i];
            if (claim[want[a]] == phaseId) {
                stuck[a]++;
            } else {
                claim[want[a]] = phaseId;
                keptMark[a] = phaseId;
                proposers[kept++] = a;
            }
        }
        // Each claimed cell now has one claimant: proposals form chains and cycles.
        for (int i = 0; i < kept; i++) {
            resolve(proposers[i]);
        }
        int moved = 0;
        for (int i = 0; i < kept; i++) {
            int a = proposers[i];
            if (moves[a]) {
                occupant[cell[a]] = NO_CELL;
                setSettled(cell[a], false, a);
            }
        }
        for (int i = 0; i < kept; i++) {
            int a = proposers[i];
            if (moves[a]) {
                cell[a] = want[a];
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
            blockVersion[team.opponent().ordinal()]++;
        }
        return moved;
    }

    /**
     * Decides whether {@code start} moves by following the chain of kept proposals whose cells are
     * wanted: a chain ending on an empty cell moves, one ending on an agent that stays does not; a cycle
     * of two is a swap and stays, a longer cycle rotates.
     */
    private void resolve(int start) {
        int depth = 0;
        int a = start;
        boolean result;
        while (true) {
            if (doneMark[a] == phaseId) {
                result = moves[a];
                break;
            }
            if (visitMark[a] == phaseId) {
                int cycleStart = chainPos[a];
                boolean rotation = depth - cycleStart >= 3;
                for (int i = cycleStart; i < depth; i++) {
                    moves[chain[i]] = rotation;
                    doneMark[chain[i]] = phaseId;
                }
                depth = cycleStart;
                result = rotation;
                break;
            }
            visitMark[a] = phaseId;
            chainPos[a] = depth;
            chain[depth++] = a;
            int o = occupant[want[a]];
            if (o == NO_CELL) {
                result = true;
                break;
            }
            if (keptMark[o] != phaseId) {
                result = false; // the occupant stays where it is
                break;
            }
            a = o;
        }
        for (int i = 0; i < depth; i++) {
            moves[chain[i]] = result;
            doneMark[chain[i]] = phaseId;
        }
    }
}
