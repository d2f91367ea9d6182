package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import org.areaprotection.grid.CellPieces;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * The planning step shared by {@link MinCutStrategy} and {@link MultiStageStrategy}: from where the
 * attackers and defenders are, choose the cells to hold and give every defender one goal.
 *
 * <ol>
 * <li><b>Race.</b> Multi-source BFS distances dA (from the attackers) and dD (from the defenders). A cell
 *     the attackers can reach is <em>holdable</em> when {@code dD - headStart + margin < dA}; target
 *     cells are always holdable (a defender on a target protects it); every other cell the attackers
 *     can reach is attackers' ground. With {@code headStart = 0} (t = 0: the attackers move first in
 *     every step, so a defender at distance dD stands on the cell after the defenders' phase of step dD
 *     and an attacker at distance dA after the attackers' phase of step dA) and {@code margin = 0} this
 *     is "some defender gets there strictly before the nearest attacker". During a run, planning just
 *     before a defenders' phase, the defenders are one phase ahead: {@code headStart = 1}. A positive
 *     margin demands slack for congestion; a negative one accepts cells reached up to -margin steps
 *     late (a seal that leaks a few attackers).</li>
 * <li><b>Cut.</b> A minimum vertex cut ({@link VertexCut}) between the attackers' ground and the
 *     targets the attackers can reach, through holdable cells only: the narrowest cells among equally
 *     small cuts, then the cut nearest the targets. The sealed set is grown target by target, nearest
 *     the defenders first, keeping a target only if the cut still fits the defenders; when they all
 *     fit, this is the minimum cut for all of them. The flow is augmented incrementally, so the cut
 *     moves outwards to enclose a whole group of targets when that is cheaper.</li>
 * <li><b>Manning.</b> Defenders whose current goal is a cut cell keep it (multi-stage); the other cut
 *     cells are matched to the other defenders by a bottleneck matching that minimises the latest
 *     arrival, then the total walk, among matchings that man every cell in time (falling back to one
 *     ignoring the race if there is none; {@link BottleneckMatching}).</li>
 * <li><b>The rest.</b> Remaining defenders go to the open targets, then to the sealed ones as a second
 *     line, each time the closest (defender, target) pair first; then to free cells near the
 *     targets; as a last resort a defender keeps its cell.</li>
 * </ol>
 * Deterministic: no randomness, ties to lower cell indices and defender numbers.
 *
 * <p>One planner per map and caller: its per-cell buffers (distances, marks, the flow network) are
 * allocated once and reused by every plan, so that replanning during a run (multi-stage) costs what the
 * plan visits, not O(cells) of allocation each time. Between plans every mark is clear again and what
 * a plan reads it first writes, so a plan does not depend on what earlier plans left: planners may be
 * lent out by the map's {@link GridMap#scratch() scratch pool}. Not thread-safe.
 */
final class CutPlanner {
    private static final int MAX_BUDGET = 4000;

    /**
     * What the planner sees.
     *
     * @param attackers    cells of the attackers that still threaten (sources)
     * @param targets      target cells to protect, distinct
     * @param defenders    every defender's cell
     * @param currentGoals every defender's current goal, or null at t = 0
     * @param headStart    phases the defenders are ahead (0 at t = 0, 1 just before a defenders' phase)
     * @param margin       extra steps a defender must be ahead (negative: may be late)
     * @param occupied     cells no defender should be sent to (attackers that have arrived)
     */
    record Situation(GridMap map, int[] attackers, int[] targets, int[] defenders, int[] currentGoals, int headStart,
            int margin, int[] occupied) {
        Situation {
            Objects.requireNonNull(map, "map");
            Objects.requireNonNull(attackers, "attackers");
            Objects.requireNonNull(occupied, "occupied");
            Objects.requireNonNull(targets, "targets");
            Objects.requireNonNull(defenders, "defenders");
            if (currentGoals != null && currentGoals.length != defenders.length) {
                throw new IllegalArgumentException(currentGoals.length + " goals for " + defenders.length + " defenders");
            }
        }
    }

    /**
     * The planner's answer.
     *
     * @param goals   one distinct goal per defender
     * @param notes   the explanation, one line per decision
     * @param groups  the cut cells, split into 8-connected pieces (one per door)
     * @param cut     the cut cells, sorted
     * @param sealed  the targets the cut seals off (sorted)
     * @param open    targets the attackers can reach that the cut does not seal (sorted)
     */
    record Plan(int[] goals, List<String> notes, List<int[]> groups, int[] cut, int[] sealed, int[] open) {
    }

    private final GridMap map;
    private final int cells;
    private final int[] queue;
    private final int[] dA;
    private final int[] dD;
    private final boolean[] isTarget;
    private final boolean[] source;
    private final boolean[] used;
    private final boolean[] taken;
    private final int[] keepOwner;
    private final CutManning manning;
    private final VertexCut vc;
    private final Goals.Nearest nearest;
    private final CellPieces groups;

    /** A planner that may read and add to the map's cached distance fields (see {@link CutManning}). */
    CutPlanner(GridMap map) {
        this(map, CutManning.Distances.MAP_FIELDS);
    }

    /** @param distances where the manning's distances come from on small maps ({@link CutManning.Distances}) */
    CutPlanner(GridMap map, CutManning.Distances distances) {
        this(map, distances, CutManning.ROUND_CELLS);
    }

    /** @param roundCells see {@link CutManning#CutManning}: 0 makes every search a round of doubling radius */
    CutPlanner(GridMap map, CutManning.Distances distances, long roundCells) {
        this.map = Objects.requireNonNull(map, "map");
        this.cells = map.cells();
        queue = new int[cells];
        dA = new int[cells];
        dD = new int[cells];
        isTarget = new boolean[cells];
        source = new boolean[cells];
        used = new boolean[cells];
        taken = new boolean[cells];
        keepOwner = new int[cells];
        Arrays.fill(keepOwner, -1);
        manning = new CutManning(map, distances, roundCells);
        vc = new VertexCut(map);
        nearest = new Goals.Nearest(map);
        groups = new CellPieces(map);
    }

    /** See {@link CutManning#keepsOwnFields}. */
    boolean keepsOwnFields() {
        return manning.keepsOwnFields();
    }

    /** See {@link CutManning#lendFields}: exact fields the caller holds, read instead of the planner's own. */
    void lendFields(int[] cells, DistanceField[] fields) {
        manning.lendFields(cells, fields);
    }

    /**
     * The plan for {@code s}, whose map must be this planner's.
     *
     * @throws IllegalArgumentException if the situation is on another map
     */
    Plan plan(Situation s) {
        if (s.map() != map) {
            throw new IllegalArgumentException("the situation is on " + s.map() + ", the planner on " + map);
        }
        int n = s.defenders().length;
        DistanceFields.bfs(map, s.attackers(), dA, queue);
        DistanceFields.bfs(map, s.defenders(), dD, queue);
        for (int t : s.targets()) {
            isTarget[t] = true;
        }
        Arrays.fill(source, false);
        int reachable = 0;
        int holdable = 0;
        for (int c = 0; c < cells; c++) {
            if (dA[c] == DistanceFields.UNREACHABLE) {
                continue;
            }
            reachable++;
            if (isTarget[c] || inTime(dD[c], dA[c], s)) {
                holdable++;
            } else {
                source[c] = true;
            }
        }
        for (int a : s.attackers()) {
            if (map.isPassable(a) && !isTarget[a] && !source[a]) {
                source[a] = true;
                holdable--;
            }
        }
        List<String> notes = new ArrayList<>();
        notes.add("race: a cell can be held when a defender reaches it strictly before the nearest attacker"
                + " (defender distance" + (s.headStart() > 0 ? " - " + s.headStart() : "")
                + (s.margin() != 0 ? (s.margin() > 0 ? " + " : " - ") + Math.abs(s.margin()) : "")
                + " < attacker distance); targets always can: " + holdable + " of the " + reachable
                + " cells the attackers can reach qualify");

        // sinks: targets the attackers can reach, nearest the defenders first
        int[] sinks = Arrays.stream(s.targets()).filter(t -> dA[t] != DistanceFields.UNREACHABLE).toArray();
        int safe = s.targets().length - sinks.length;
        long[] keyed = new long[sinks.length];
        for (int i = 0; i < sinks.length; i++) {
            keyed[i] = ((long) dD[sinks[i]] << 32) | sinks[i];
        }
        Arrays.sort(keyed);
        for (int i = 0; i < sinks.length; i++) {
            sinks[i] = (int) keyed[i];
        }
        if (safe > 0) {
            notes.add(safe + " target" + (safe == 1 ? "" : "s") + " no attacker can reach: nothing to seal there");
        }

        int budget = Math.min(Math.min(n, sinks.length), MAX_BUDGET);
        int[] cut = new int[0];
        int[] sealed = new int[0];
        int[] open = sinks.clone();
        if (sinks.length > 0 && budget > 0) {
            // the narrow-cell weights from the start: a sink fits the budget under them exactly when it
            // does by cells (VertexCut), and the final flow is as maximum as after a second stage, so the
            // cut nearest the sinks is the same; found in a third fewer augmenting paths (the paper matrix)
            vc.reset(source, budget, true);
            boolean all = true;
            for (int t : sinks) {
                all &= vc.tryAddSink(t);
            }
            cut = vc.cutCells();
            if (cut.length != vc.cutSize()) {
                throw new IllegalStateException("cut of " + cut.length + " cells for a flow worth " + vc.cutSize());
            }
            sealed = Arrays.stream(sinks).filter(vc::isSink).sorted().toArray();
            open = Arrays.stream(sinks).filter(t -> !vc.isSink(t)).toArray();
            if (all) {
                notes.add("sealing all " + sinks.length + " targets the attackers can reach takes a cut of " + cut.length
                        + " cell" + (cut.length == 1 ? "" : "s") + "; " + n + " defender" + (n == 1 ? "" : "s") + ": holding the cut");
            } else {
                notes.add("too few defenders to seal all " + sinks.length + " targets (the cheapest cut needs more than "
                        + n + " cells): a cut of " + cut.length + " cells seals " + sealed.length
                        + " of them, grown target by target nearest the defenders first; " + open.length + " stay open");
            }
        } else if (sinks.length > 0) {
            notes.add("no defenders: all " + sinks.length + " targets stay open");
        }
        Arrays.sort(open);

        int[] goals = new int[n];
        Arrays.fill(goals, -1);
        Arrays.fill(used, false);
        int[] keepOwner = null;
        if (s.currentGoals() != null) {
            keepOwner = this.keepOwner;
            for (int d = 0; d < n; d++) {
                int g = s.currentGoals()[d];
                if (g >= 0 && g < cells) {
                    keepOwner[g] = d;
                }
            }
        }
        manning.man(s, cut, dA, isTarget, goals, used, keepOwner, notes);
        int[] openByDefenders = sortByDistance(open, dD);
        manning.place(s, openByDefenders, "open target", goals, used, keepOwner, notes);
        manning.place(s, sortByDistance(sealed, dD), "sealed target (second line)", goals, used, keepOwner, notes);
        fill(s, goals, used, notes);
        // leave the marks as a new planner's: only these entries were set
        for (int t : s.targets()) {
            isTarget[t] = false;
        }
        if (s.currentGoals() != null) {
            for (int g : s.currentGoals()) {
                if (g >= 0 && g < cells) {
                    keepOwner[g] = -1;
                }
            }
        }
        return new Plan(goals, notes, groups.of(cut), cut, sealed, open);
    }

    private static boolean inTime(int defender, int attacker, Situation s) {
        return defender != DistanceFields.UNREACHABLE && (long) defender - s.headStart() + s.margin() < attacker;
    }

    /** Defenders still without a goal: free cells nearest the targets, else their own cell, else any free cell. */
    private void fill(Situation s, int[] goals, boolean[] used, List<String> notes) {
        int[] free = CutManning.freeDefenders(goals);
        if (free.length == 0) {
            return;
        }
        System.arraycopy(used, 0, taken, 0, cells); // nor where an attacker stands: it may be there for good
        for (int a : s.attackers()) {
            taken[a] = true;
        }
        for (int c : s.occupied()) {
            taken[c] = true;
        }
        int[] near = s.targets().length > 0 ? nearest.freeCells(s.targets(), taken, free.length) : new int[0];
        for (int c : near) {
            used[c] = true;
        }
        for (int i = 0; i < free.length; i++) {
            int d = free[i];
            int own = s.defenders()[d];
            if (i < near.length) {
                goals[d] = near[i];
                notes.add("defender " + d + " -> free cell " + map.format(near[i]) + " near the targets");
            } else if (!used[own]) {
                goals[d] = own;
                used[own] = true;
                notes.add("defender " + d + " stays at " + map.format(own));
            } else {
                for (int c = 0; c < map.cells(); c++) {
                    if (map.isPassable(c) && !used[c]) {
                        goals[d] = c;
                        used[c] = true;
                        break;
                    }
                }
                notes.add("defender " + d + " -> " + map.format(goals[d]) + " (nothing better left)");
            }
        }
    }

    private static int[] sortByDistance(int[] cellsIn, int[] dist) {
        long[] keyed = new long[cellsIn.length];
        for (int i = 0; i < cellsIn.length; i++) {
            keyed[i] = ((long) dist[cellsIn[i]] << 32) | cellsIn[i];
        }
        Arrays.sort(keyed);
        int[] out = new int[cellsIn.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = (int) keyed[i];
        }
        return out;
    }

}
