package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.BoundedBfs;
import org.areaprotection.grid.GridMap;

/**
 * Bottleneck simulation (docs/model.md §5, the paper's Alg. 1 and its SIM column): find the cells where the
 * attackers' likely paths crowd through a narrow gap between obstacles and send defenders to close them.
 *
 * <ol>
 * <li>Guess every attacker's target: a random permutation of the targets (the run's generator).</li>
 * <li>Estimate each attacker's path: a shortest path to its guessed target avoiding the forbidden set F
 *     ({@link PathEstimator}; F is empty at first): a bidirectional BFS while attackers x cells is at most
 *     {@code bottleneck.searchBudget}, above it A* with the Manhattan heuristic (another shortest path).</li>
 * <li>f(v) = number of estimated paths through v. Candidates are taken by largest f, then nearest to the
 *     centroid of the defenders' starts (squared Euclidean distance, exact in integers), then lower cell.</li>
 * <li>Search the vicinity of the candidate w ({@link Vicinity}); cells in F and rejected cells count as
 *     blocked there. No bottleneck within radius R: w is not tried again and the next candidate follows
 *     (or, with {@code bottleneck.stopAtFirstMiss}, the loop ends as in the authors' prototype).</li>
 * <li>False bottleneck test ({@code bottleneck.rejectFalse}): the estimated paths through B are
 *     re-estimated with B added to F. If none got longer or was cut, B is rejected: w and B's cells are
 *     not tried as candidates again and B's cells count as blocked in later vicinity searches (closing
 *     them changes nothing for the attackers, so they may as well be wall).</li>
 * <li>If B needs more defenders than are free, the loop ends. Otherwise B's cells go to the nearest free
 *     defenders (repeatedly the pair of smallest static distance; ties to the lower defender, then the
 *     lower cell), B joins F (and counts as wall in later vicinity searches), the re-estimated paths
 *     replace the old ones, and the loop repeats; w stays a candidate, since with B closed its vicinity
 *     may show the next gap. The loop also ends when every defender has a goal or no candidate is
 *     left.</li>
 * <li>Defenders still free get distinct random targets among those no defender holds yet; any beyond
 *     those go to the free cells nearest the targets.</li>
 * </ol>
 *
 * <p>Paths that do not cross a newly forbidden cell are kept from one iteration to the next: they are
 * still shortest paths avoiding the larger F, so re-estimating them could only change which of several
 * equally short paths is taken. This keeps an iteration's cost proportional to the paths through B.
 *
 * <p>The allocation's groups are the accepted bottlenecks (cells in path order); its explanation lists
 * every bottleneck accepted and rejected, the vertices skipped, why the loop ended and where the leftover
 * defenders went. A pure function of (view, parameters, generator).
 *
 * <p>Cost: one bidirectional BFS per attacker at the start; per tested B, with the false-bottleneck test, the
 * lengths of the paths through it by A* (until one is longer or cut: a false bottleneck ends there), then
 * one BFS per path through each B kept;
 * O(R^2) per vicinity search; no distance field of the map's cache is read or filled.
 */
final class BottleneckStrategy implements Strategy {
    static final String NAME = "bottleneck";
    private static final String RADIUS = StrategySettings.Bottleneck.RADIUS.key();
    private static final String BORDER_BLOCKED = StrategySettings.Bottleneck.BORDER_BLOCKED.key();
    private static final String STOP_AT_FIRST_MISS = StrategySettings.Bottleneck.STOP_AT_FIRST_MISS.key();
    private static final String REJECT_FALSE = StrategySettings.Bottleneck.REJECT_FALSE.key();

    private final int radius;
    private final boolean borderBlocked;
    private final boolean stopAtFirstMiss;
    private final boolean rejectFalse;
    private final long searchBudget;

    /** A strategy with these settings (their ranges are checked by the record). */
    BottleneckStrategy(StrategySettings.Bottleneck settings) {
        this.radius = settings.radius();
        this.borderBlocked = settings.borderBlocked();
        this.stopAtFirstMiss = settings.stopAtFirstMiss();
        this.rejectFalse = settings.rejectFalse();
        this.searchBudget = settings.searchBudget();
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public Allocation allocate(DefenderView view, SplittableRandom rng) {
        return new Run(view, rng).allocate();
    }

    /** The state of one allocation. */
    private final class Run {
        private final DefenderView view;
        private final SplittableRandom rng;
        private final GridMap map;
        private final int m;
        private final int n;
        private final int[] attackerStarts;
        private final int[] guess;
        private final int[][] paths;
        private final int[] f;
        private final PathEstimator estimator;
        private final Vicinity vicinity;
        private final boolean[] tried;
        private final boolean[] vicinityBlocked; // F plus rejected cells
        private final int[] goals;
        private int free;
        private final List<String> notes = new ArrayList<>();
        private final List<int[]> groups = new ArrayList<>();
        private final long sumX;
        private final long sumY;
        private int[] candidates = new int[0];
        private int candidateCount;
        private int next;
        private final int[] mark;
        private final BoundedBfs bfs;
        private int markStamp;
        // vertices without a bottleneck since the last event, for one summary line
        private int misses;
        private int firstMiss = -1;

        Run(DefenderView view, SplittableRandom rng) {
            this.view = view;
            this.rng = rng;
            this.map = view.map();
            this.m = view.attackers();
            this.n = view.defenders();
            this.attackerStarts = view.attackerStarts();
            this.guess = new int[m];
            this.paths = new int[m][];
            this.f = new int[map.cells()];
            this.estimator = new PathEstimator(map, (long) m * map.cells() > searchBudget);
            this.vicinity = new Vicinity(map, radius, borderBlocked);
            this.tried = new boolean[map.cells()];
            this.vicinityBlocked = new boolean[map.cells()];
            this.mark = new int[map.cells()];
            this.bfs = new BoundedBfs(map);
            this.goals = new int[n];
            Arrays.fill(goals, -1);
            this.free = n;
            long sx = 0;
            long sy = 0;
            for (int d = 0; d < n; d++) {
                sx += map.x(view.defenderStart(d));
                sy += map.y(view.defenderStart(d));
            }
            this.sumX = sx;
            this.sumY = sy;
        }

        Allocation allocate() {
            notes.add("parameters: " + RADIUS + "=" + radius + " " + BORDER_BLOCKED + "=" + borderBlocked + " "
                    + STOP_AT_FIRST_MISS + "=" + stopAtFirstMiss + " " + REJECT_FALSE + "=" + rejectFalse);
            if (estimator.guided()) {
                notes.add("paths estimated by A* with the Manhattan heuristic: " + m + " attackers x " + map.cells()
                        + " cells is above " + StrategySettings.Bottleneck.SEARCH_BUDGET.key() + "=" + searchBudget);
            }
            if (m != view.targetCount()) {
                throw new IllegalArgumentException(m + " attackers but " + view.targetCount() + " targets");
            }
            int[] perm = Goals.permutation(m, rng);
            int reachable = 0;
            for (int a = 0; a < m; a++) {
                guess[a] = view.target(perm[a]);
                paths[a] = estimator.path(attackerStarts[a], guess[a]);
                if (paths[a] != null) {
                    reachable++;
                    count(paths[a], +1);
                }
            }
            notes.add("guessed a random target for each of the " + m + " attackers; " + reachable
                    + " estimated paths reach their guessed target");
            if (n > 0) {
                loop();
            }
            BottleneckManning.leftovers(view, goals, rng, notes);
            return new Allocation(goals, notes, groups);
        }

        private void loop() {
            rebuildCandidates();
            int found = 0;
            while (true) {
                if (free == 0) {
                    flushMisses();
                    notes.add("stop: every defender holds a bottleneck cell");
                    return;
                }
                int w = nextCandidate();
                if (w < 0) {
                    flushMisses();
                    notes.add(m == 0 ? "stop: there are no attackers" : livePaths() == 0 ? "stop: every estimated path is cut"
                            : "stop: no vertex on the estimated paths is left to try");
                    return;
                }
                Vicinity.Found b = vicinity.search(w, vicinityBlocked, f, m);
                if (b == null) {
                    tried[w] = true;
                    if (stopAtFirstMiss) {
                        flushMisses();
                        notes.add("stop: no bottleneck within radius " + radius + " of vertex " + map.format(w) + " on "
                                + f[w] + " estimated paths (" + STOP_AT_FIRST_MISS + "=true)");
                        return;
                    }
                    if (misses++ == 0) {
                        firstMiss = w;
                    }
                    continue;
                }
                flushMisses();
                int[] cells = b.cells();
                String what = cellList(cells) + " [" + cells.length + (cells.length == 1 ? " cell" : " cells")
                        + "] grown from vertex " + map.format(w) + " on " + f[w] + " of " + m + " estimated paths (radius "
                        + b.radius() + ", " + b.components() + " obstacle components)";
                // re-estimate the paths through B with B forbidden. With the false-bottleneck test, their
                // lengths come first (A*, exact and cheap): a false bottleneck, the most common outcome, then
                // costs no new paths, and the paths themselves (the estimator's own search, the same paths as
                // ever) are found only for a B that is kept. Guided estimators find paths by A* anyway.
                int[] through = pathsThrough(cells);
                estimator.setForbidden(cells, true);
                int[][] replanned = null;
                boolean rejected;
                if (rejectFalse && !estimator.guided()) {
                    rejected = !anyLongerOrCut(through);
                } else {
                    if (rejectFalse) {
                        replanned = replan(through);
                    }
                    rejected = rejectFalse && longer(through, replanned) + cut(replanned) == 0;
                }
                if (rejected) {
                    estimator.setForbidden(cells, false);
                    tried[w] = true;
                    for (int c : cells) {
                        tried[c] = true;
                        vicinityBlocked[c] = true;
                    }
                    notes.add("rejected " + what + ": " + effect(0, 0, through.length) + " (false bottleneck)");
                    continue;
                }
                if (cells.length > free) {
                    estimator.setForbidden(cells, false);
                    notes.add("stop: " + what + " needs " + cells.length + " defenders but only " + free + " are free");
                    return;
                }
                if (replanned == null) {
                    replanned = replan(through);
                }
                // w stays a candidate: with B now wall, its vicinity may show the next gap
                found++;
                notes.add("bottleneck " + found + ": " + what + "; " + effect(longer(through, replanned), cut(replanned), through.length));
                free -= BottleneckManning.assign(view, bfs, cells, goals, free, notes);
                for (int c : cells) {
                    vicinityBlocked[c] = true;
                }
                groups.add(cells.clone());
                for (int i = 0; i < through.length; i++) {
                    int a = through[i];
                    count(paths[a], -1);
                    paths[a] = replanned[i];
                    if (paths[a] != null) {
                        count(paths[a], +1);
                    }
                }
                rebuildCandidates();
            }
        }

        /** The estimated paths of these attackers with the current F (null where cut). */
        private int[][] replan(int[] through) {
            int[][] replanned = new int[through.length][];
            for (int i = 0; i < through.length; i++) {
                replanned[i] = estimator.path(attackerStarts[through[i]], guess[through[i]]);
            }
            return replanned;
        }

        /** Whether, with the current F, the shortest path of one of these attackers is longer than its estimate or cut. */
        private boolean anyLongerOrCut(int[] through) {
            for (int a : through) {
                int d = estimator.distance(attackerStarts[a], guess[a]);
                if (d < 0 || d + 1 > paths[a].length) {
                    return true;
                }
            }
            return false;
        }

        /** How many replanned paths are longer than the attackers' estimates. */
        private int longer(int[] through, int[][] replanned) {
            int k = 0;
            for (int i = 0; i < through.length; i++) {
                if (replanned[i] != null && replanned[i].length > paths[through[i]].length) {
                    k++;
                }
            }
            return k;
        }

        /** How many replanned paths are cut. */
        private int cut(int[][] replanned) {
            int k = 0;
            for (int[] p : replanned) {
                if (p == null) {
                    k++;
                }
            }
            return k;
        }

        private String effect(int longer, int cut, int through) {
            return through == 0 ? "no estimated path goes through it"
                    : "blocking it lengthens " + longer + " and cuts " + cut + " of the " + through + " estimated paths through it";
        }

        private void flushMisses() {
            if (misses > 0) {
                notes.add(misses + (misses == 1 ? " vertex" : " vertices") + " without a bottleneck within radius " + radius
                        + " skipped, the first " + map.format(firstMiss) + " on " + f[firstMiss] + " estimated paths");
                misses = 0;
                firstMiss = -1;
            }
        }

        private void count(int[] path, int delta) {
            for (int c : path) {
                f[c] += delta;
            }
        }

        private int livePaths() {
            int k = 0;
            for (int[] p : paths) {
                if (p != null) {
                    k++;
                }
            }
            return k;
        }

        /** Attackers whose estimated path enters a cell of {@code cells}, in index order. */
        private int[] pathsThrough(int[] cells) {
            markStamp++;
            for (int c : cells) {
                mark[c] = markStamp;
            }
            int[] out = new int[m];
            int k = 0;
            for (int a = 0; a < m; a++) {
                int[] p = paths[a];
                if (p == null) {
                    continue;
                }
                for (int c : p) {
                    if (mark[c] == markStamp) {
                        out[k++] = a;
                        break;
                    }
                }
            }
            return Arrays.copyOf(out, k);
        }

        /** Every cell on an estimated path, not yet tried and not forbidden, in candidate order. */
        private void rebuildCandidates() {
            markStamp++;
            int k = 0;
            for (int[] p : paths) {
                if (p == null) {
                    continue;
                }
                for (int c : p) {
                    if (mark[c] != markStamp) {
                        mark[c] = markStamp;
                        if (!tried[c] && !estimator.isForbidden(c)) {
                            if (k == candidates.length) {
                                candidates = Arrays.copyOf(candidates, Math.max(64, 2 * k));
                            }
                            candidates[k++] = c;
                        }
                    }
                }
            }
            candidateCount = k;
            next = 0;
            IntSort.sort(candidates, k, (a, b) -> {
                if (f[a] != f[b]) {
                    return f[a] > f[b] ? -1 : 1;
                }
                int byDistance = Long.compare(centroidDistance(a), centroidDistance(b));
                return byDistance != 0 ? byDistance : Integer.compare(a, b);
            });
        }

        /** Squared distance to the defenders' centroid, times n^2 so that it is an exact integer. */
        private long centroidDistance(int c) {
            long dx = (long) n * map.x(c) - sumX;
            long dy = (long) n * map.y(c) - sumY;
            return dx * dx + dy * dy;
        }

        private int nextCandidate() {
            while (next < candidateCount) {
                int c = candidates[next++];
                if (!tried[c] && f[c] > 0 && !estimator.isForbidden(c)) {
                    return c;
                }
            }
            return -1;
        }

        private String cellList(int[] cells) {
            StringBuilder sb = new StringBuilder();
            for (int i = 0; i < cells.length; i++) {
                if (i > 0) {
                    sb.append(' ');
                }
                sb.append(map.format(cells[i]));
            }
            return sb.toString();
        }
    }
}
