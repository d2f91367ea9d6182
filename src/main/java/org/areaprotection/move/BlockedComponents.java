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
 *     blocks the team closed, valid while the version holds and made on demand (the start's component,
 *     when a question first needs it). A failure the labels catch
 *     counts as the size of the start's component, the work it saved, so labels stay in use while
 *     failures go on and are dropped when they stop.
 * <li><b>Certificates.</b> A failed search leaves the cells that blocked it around the side it closed
 *     off (the start's component, or the goal's pocket; {@link AStar#failureCertificate}). While the agent
 *     stands where it did, keeps its goal, and every one of those cells is still blocked, the side can
 *     only have shrunk and the same search fails again: checking costs the certificate's length, however
 *     much else moved. This is what keeps crowds shut out by a defended door cheap: the defenders behind
 *     the door move every phase, which voids the version cache, but the door stays shut. A local
 *     repair's failure has its own certificate, checked with the cells the next repair marks blocked.
 * <li><b>Failed regions.</b> The side a failure closed off, with its certificate, answers any agent's
 *     search between a cell inside and one outside while the wall holds ({@link FailedRegions}). When
 *     part of an agent's own certificate has opened, the side may still be cut off by the cells behind
 *     (a crowd shuffling outside the door): a few cells' look from the opened ones tells
 *     ({@link FailedRegions#closedAgain}).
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
    private final int[] certStart; // certificate -> the start of its failed search, or -1
    private final int[] certGoal;
    private final int[] certLen;
    private final long[] certTicket; // the failed region recorded with the certificate ({@link FailedRegions#closedAgain})
    private final long[] certWork; // the expansions the certified search took: what each reuse saves
    private final int[][] certCells;
    private final int[] certBuffer = new int[AStar.MAX_BOUNDARY];
    private final FailedRegions regions;
    private Team labelledTeam;
    private long labelledVersion = -1;
    /** The first label of the current version's labelling; entries of {@link #component} below it are stale. */
    private int labelBase;
    private int nextLabel;

    BlockedComponents(GridMap map, MoverCells scratch, int attackers, int agents) {
        this.map = map;
        this.scratch = scratch;
        this.attackers = attackers;
        this.failedAtVersion = new long[agents];
        // per agent two certificates, [2a] of its plain search, [2a + 1] of its local repair
        this.certStart = new int[2 * agents];
        java.util.Arrays.fill(certStart, -1);
        this.certGoal = new int[2 * agents];
        this.certLen = new int[2 * agents];
        this.certWork = new long[2 * agents];
        this.certTicket = new long[2 * agents];
        this.certCells = new int[2 * agents][];
        this.regions = new FailedRegions(scratch, map);
    }

    /**
     * Keeps the certificate of the search that has just failed for {@code agent} from {@code start} to
     * {@code goal} ({@code repair}: a local repair's, with the cells next to the agent blocked too), if it
     * has one, with the {@code work} it cost. O(certificate); allocates only when the agent's buffer grows.
     */
    void certify(int agent, boolean repair, int start, int goal, AStar astar, long work) {
        int k = 2 * agent + (repair ? 1 : 0);
        int len = astar.failureCertificate(certBuffer);
        if (len < 0) {
            certStart[k] = -1;
            return;
        }
        certTicket[k] = regions.record(certBuffer, len, astar, work);
        int[] mine = certCells[k];
        if (mine == null || mine.length < len) {
            mine = new int[Math.max(8, Integer.highestOneBit(Math.max(1, len)) * 2)];
            certCells[k] = mine;
        }
        System.arraycopy(certBuffer, 0, mine, 0, len);
        certLen[k] = len;
        certWork[k] = work;
        certStart[k] = start;
        certGoal[k] = goal;
    }

    /**
     * True when a certificate says that the agent's search from {@code start} to {@code goal} fails now:
     * its plain one with {@code plain} (what blocks its plain searches: opponents, settled cells) closed,
     * or in a local repair ({@code repair} non-null: {@code plain} and the cells the repair marks) its plain
     * or its repair one with {@code repair} closed; a certificate whose wall has opened in part also tells
     * it while its region still cuts start from goal ({@link FailedRegions#closedAgain}). A failure the
     * plain certificate tells under
     * {@code plain} is recorded for the agent, as a labelled one is, since the plain search fails too;
     * one told only with the repair's marks is not. O(certificates).
     */
    boolean certified(int agent, int start, int goal, Team team, Components.Closed plain, Components.Closed repair) {
        long work = holds(2 * agent, start, goal, plain) ? certWork[2 * agent] : regions.failing(start, goal, plain);
        if (work < 0 && reopened(2 * agent, start, goal, plain)) {
            work = certWork[2 * agent];
        }
        if (work >= 0) {
            failedAtVersion[agent] = blockVersion[team.ordinal()] + 1;
            // counted as wasted, as a labelled failure is, so that the labels stay in use for the searches
            // certificates do not cover while failures go on
            wastedThisPhase[team.ordinal()] += work;
            return true;
        }
        return repair != null && (holds(2 * agent, start, goal, repair) || holds(2 * agent + 1, start, goal, repair)
                || regions.failing(start, goal, repair) >= 0 || reopened(2 * agent, start, goal, repair)
                || reopened(2 * agent + 1, start, goal, repair));
    }

    /** Certificate {@code k}'s search, from the same start to the same goal, still cut off by its region though its wall opened. */
    private boolean reopened(int k, int start, int goal, Components.Closed closed) {
        return certStart[k] == start && certGoal[k] == goal && regions.closedAgain(certTicket[k], start, goal, closed);
    }

    /** Clears what this run put into the pooled arrays. */
    void release() {
        regions.release();
    }

    private boolean holds(int k, int start, int goal, Components.Closed closed) {
        if (certStart[k] != start || certGoal[k] != goal) {
            return false;
        }
        int[] cells = certCells[k];
        for (int i = certLen[k] - 1; i >= 0; i--) {
            if (!closed.closed(cells[i])) {
                return false; // a way may be open; the next failed search replaces the certificate
            }
        }
        return true;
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
        certStart[2 * agent] = -1;
        certStart[2 * agent + 1] = -1;
    }

    /** Forgets the agent's failed search (its goal changed). */
    void forget(int agent) {
        failedAtVersion[agent] = 0;
        certStart[2 * agent] = -1;
        certStart[2 * agent + 1] = -1;
    }

    /**
     * True when failures have wasted a labelling's worth of work lately and the labels (of the map with
     * what blocks the team's planning closed, read from the cells' codes, for the team's current version) put start and goal apart; such a
     * failure is recorded for the agent.
     *
     * <p>The labels are made on demand: only the start's component is labelled, when a question first
     * needs it in this version, so one labelling costs the components asked about, not the map (the
     * paper's matrix under bottleneck: about 2,600 of the 5,300 open cells for the first question of a
     * version). A goal not labelled with the start's label once the start's component is complete lies
     * outside it: the same answer as a labelling of the whole map. Labels of earlier versions stay in the
     * array below {@link #labelBase}, so nothing is cleared per version.
     */
    boolean apart(int agent, int start, int goal, Team team) {
        int t = team.ordinal();
        if (wastedThisPhase[t] + wastedLastPhase[t] < map.cells()) {
            return false;
        }
        long version = blockVersion[t];
        if (component == null) {
            scratch.ensureLabels(map.cells());
            component = scratch.component;
            componentSize = scratch.componentSize;
            java.util.Arrays.fill(component, 0, map.cells(), -1); // the pool's array holds an earlier run's labels
            nextLabel = 0;
        }
        if (labelledTeam != team || labelledVersion != version) {
            if (nextLabel > Integer.MAX_VALUE - map.cells()) {
                java.util.Arrays.fill(component, 0, map.cells(), -1);
                nextLabel = 0;
            }
            labelBase = nextLabel; // every label below it is stale
            labelledTeam = team;
            labelledVersion = version;
        }
        int cs = component[start];
        int mask = team == Team.ATTACKERS ? MoverCells.BLOCKS_ATTACKERS : MoverCells.BLOCKS_DEFENDERS;
        if (cs < labelBase && map.isPassable(start) && (scratch.planBlock[start] & mask) == 0) {
            cs = nextLabel++;
            componentSize[cs - labelBase] = labelFrom(start, cs, mask);
        }
        if (cs >= labelBase && component[goal] == cs) {
            return false;
        }
        failedAtVersion[agent] = version + 1;
        wastedThisPhase[t] += cs >= labelBase ? componentSize[cs - labelBase] : 1;
        return true;
    }

    /**
     * {@code grid.Components.labelFrom} with the team's closed cells read from the cells' codes ({@code mask}:
     * the team's bit, what {@code closed} of {@link #apart} tests), so the loop makes no call per cell: the
     * same cells get {@code id}. O(the component's cells).
     */
    private int labelFrom(int seed, int id, int mask) {
        int[] comp = component;
        int[] queue = scratch.bfsQueue;
        byte[] codes = scratch.planBlock;
        int base = labelBase;
        int w = map.width();
        int cells = map.cells();
        int head = 0;
        int tail = 0;
        comp[seed] = id;
        queue[tail++] = seed;
        while (head < tail) {
            int c = queue[head++];
            int x = c % w;
            int n = c - w;
            if (n >= 0 && comp[n] < base && map.isPassable(n) && (codes[n] & mask) == 0) {
                comp[n] = id;
                queue[tail++] = n;
            }
            n = c - 1;
            if (x > 0 && comp[n] < base && map.isPassable(n) && (codes[n] & mask) == 0) {
                comp[n] = id;
                queue[tail++] = n;
            }
            n = c + 1;
            if (x < w - 1 && comp[n] < base && map.isPassable(n) && (codes[n] & mask) == 0) {
                comp[n] = id;
                queue[tail++] = n;
            }
            n = c + w;
            if (n < cells && comp[n] < base && map.isPassable(n) && (codes[n] & mask) == 0) {
                comp[n] = id;
                queue[tail++] = n;
            }
        }
        return tail;
    }
}
