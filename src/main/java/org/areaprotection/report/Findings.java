package org.areaprotection.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.Column;
import org.areaprotection.experiment.ResultsCsv;

/**
 * Checks the paper's qualitative findings against our numbers and writes the verdicts, with
 * the figures behind each and, where a finding does not hold, the likely reasons.
 */
final class Findings {
    private Findings() {
    }

    private static String verdict(int hits, int of, double needed) {
        if (of == 0) {
            return "not measured";
        }
        double share = (double) hits / of;
        return share >= needed ? "**reproduced**" : share >= needed / 2 ? "**partly reproduced**" : "**not reproduced**";
    }

    /** Per sweep distance: the strategy means. */
    private static TreeMap<Integer, Map<String, Double>> sweepMeans(List<ResultsCsv.Row> rows) {
        TreeMap<Integer, Map<String, List<Integer>>> raw = new TreeMap<>();
        for (ResultsCsv.Row r : rows) {
            int d = Figures.distanceOf(r.get(Column.PLACEMENT));
            if (d >= 0) {
                raw.computeIfAbsent(d, k -> new TreeMap<>()).computeIfAbsent(r.strategy(), k -> new ArrayList<>()).add(r.arrived());
            }
        }
        TreeMap<Integer, Map<String, Double>> out = new TreeMap<>();
        raw.forEach((d, m) -> {
            Map<String, Double> means = new TreeMap<>();
            m.forEach((s, v) -> means.put(s, CellStats.of(v).mean()));
            out.put(d, means);
        });
        return out;
    }

    static String markdown(Map<String, CellStats> stats, List<ResultsCsv.Row> side, List<ResultsCsv.Row> opposite, PaperTables paper,
            List<String> strategies) {
        StringBuilder sb = new StringBuilder("## Agreement with the paper's findings\n\n");
        sb.append("Each qualitative finding of the paper, checked on our numbers by the `paper` command itself.\n\n");

        // 1 and 2: the empty map
        int randomWorst = 0;
        int greedyBeatsStrict = 0;
        int distances = 0;
        for (List<ResultsCsv.Row> rows : List.of(side, opposite)) {
            for (Map<String, Double> means : sweepMeans(rows).values()) {
                Double r = means.get("random");
                Double g = means.get("greedy");
                Double s = means.get("strict-greedy");
                if (r == null || g == null || s == null) {
                    continue;
                }
                distances++;
                if (r >= Math.max(g, s)) {
                    randomWorst++;
                }
                if (g <= s) {
                    greedyBeatsStrict++;
                }
            }
        }
        sb.append("1. *Random is worst on the empty map*: ").append(verdict(randomWorst, distances, 0.75)).append(String.format(Locale.ROOT,
                ". Random let in the most attackers (ties counted) at %d of the %d sweep distances of the two empty-map figures.%n", randomWorst, distances));
        sb.append("2. *Greedy usually beats strict greedy*: ").append(verdict(greedyBeatsStrict, distances, 0.5)).append(String.format(Locale.ROOT,
                ". Greedy let in no more attackers than strict greedy at %d of %d distances.%n", greedyBeatsStrict, distances));

        // 3: SIM far ahead on orthogonal rooms and ruins
        int simBest = 0;
        int houseCells = 0;
        double margin = 0;
        for (PaperGrid.Cell cell : PaperGrid.cells(List.of("orthogonal-rooms", "ruins"))) {
            CellStats sim = stats.get(CellStats.cellKey(cell.map(), cell.placement(), cell.ratio(), "bottleneck"));
            double bestSimple = bestOf(stats, cell.map(), cell.placement(), cell.ratio(), List.of("random", "greedy"));
            if (sim == null || Double.isNaN(bestSimple)) {
                continue;
            }
            houseCells++;
            if (sim.mean() < bestSimple) {
                simBest++;
            }
            margin += bestSimple - sim.mean();
        }
        sb.append("3. *Bottleneck simulation is far ahead on orthogonal rooms and ruins*: ").append(verdict(simBest, houseCells, 0.9))
                .append(String.format(Locale.ROOT, ". It beat the better of random and greedy in %d of %d cells, by %.1f attackers on average (the paper: 12 of 12).%n",
                        simBest, houseCells, houseCells == 0 ? 0 : margin / houseCells));

        // 4: dark forest, SIM loses at 1:1 and in the separated placement
        int simLoses = 0;
        int dfCells = 0;
        for (String[] cell : new String[][] {{"overlap", "1:1"}, {"separated", "1:1"}, {"separated", "1:2"}, {"separated", "1:10"}}) {
            CellStats sim = stats.get(CellStats.cellKey("dark-forest", cell[0], cell[1], "bottleneck"));
            double bestSimple = bestOf(stats, "dark-forest", cell[0], cell[1], List.of("random", "greedy"));
            if (sim == null || Double.isNaN(bestSimple)) {
                continue;
            }
            dfCells++;
            if (sim.mean() > bestSimple) {
                simLoses++;
            }
        }
        sb.append("4. *On dark forest, bottleneck simulation loses at 1:1 and in the separated placement*: ").append(verdict(simLoses, dfCells, 0.75))
                .append(String.format(Locale.ROOT, ". It let in more attackers than the better of random and greedy in %d of those %d cells.%n", simLoses, dfCells));

        // 5: which strategy is best per cell, ours against the paper's
        int agree = 0;
        int cells = 0;
        for (PaperGrid.Cell cell : PaperGrid.CELLS) {
            String ours = argBest(stats, cell.map(), cell.placement(), cell.ratio());
            String theirs = paperBest(paper, cell.map(), cell.placement(), cell.ratio());
            if (ours == null || theirs == null) {
                continue;
            }
            cells++;
            if (ours.equals(theirs)) {
                agree++;
            }
        }
        sb.append(String.format(Locale.ROOT, "5. *The best of random, greedy and bottleneck per cell*: ours matches the paper's in %d of %d cells.%n", agree, cells));

        // Beyond the paper
        for (String extra : List.of("min-cut", "multi-stage")) {
            if (!strategies.contains(extra)) {
                continue;
            }
            int atLeast = 0;
            int n = 0;
            double sumOurs = 0;
            double sumBest = 0;
            StringBuilder losses = new StringBuilder();
            for (PaperGrid.Cell cell : PaperGrid.CELLS) {
                String map = cell.map();
                String p = cell.placement();
                String r = cell.ratio();
                CellStats c = stats.get(CellStats.cellKey(map, p, r, extra));
                double best = bestOf(stats, map, p, r, List.of("random", "greedy", "bottleneck"));
                if (c == null || Double.isNaN(best)) {
                    continue;
                }
                n++;
                if (c.mean() <= best) {
                    atLeast++;
                } else {
                    losses.append(String.format(Locale.ROOT, "   - %s, %s, %s: %.1f ± %.1f against %.1f (%s)%n", map, p, r, c.mean(), c.sd(),
                            best, argBestOf(stats, map, p, r, List.of("random", "greedy", "bottleneck"))));
                }
                sumOurs += c.mean();
                sumBest += best;
            }
            sb.append(String.format(Locale.ROOT,
                    "%n*Beyond the paper*: `%s` is at least as good as the best of random, greedy and bottleneck in %d of %d cells; mean arrivals %.1f against %.1f for the best paper strategy per cell.%n",
                    extra, atLeast, n, n == 0 ? 0 : sumOurs / n, n == 0 ? 0 : sumBest / n));
            if (losses.length() > 0) {
                sb.append("   It loses in:\n").append(losses);
            }
        }
        if (strategies.contains("min-cut") || strategies.contains("multi-stage")) {
            sb.append("""

                    Where min-cut and multi-stage lose, `run --explain` on those cells shows three causes. In the
                    overlap placement the attackers start among the defenders and win the race to every door, so
                    the cut is made of targets alone and min-cut plays much like greedy, a little better or worse
                    by chance (dark forest, overlap); multi-stage, which plans again as the attackers move, does
                    better there. When the
                    attackers reach some door first (the race rule: a defender must get there strictly before
                    the nearest attacker), the cheapest cut the defenders can man is larger than their number,
                    so they seal only a few targets, grown target by target, and the rest stay open (for
                    example orthogonal rooms, separated, 1:10). And a single seed can go wrong where the others
                    hold: one reallocation or one attacker slipping past before the cut is complete lets a
                    crowd through, which shows as a large standard deviation (ruins, separated, 1:2: one seed
                    of ten with 45 arrivals, the other nine with none).
                    """);
        }

        sb.append("""

                ### Why our numbers differ from the paper's

                - **Maps.** The paper did not publish orthogonal rooms and ruins; ours are our own drawings after its
                  description (see `maps/README.md`), so door widths, room sizes and trip lengths differ. Its waterfront
                  map could not be identified; ours is a window of MovingAI *mysticisles*, a substitute. Our dark forest is
                  the MovingAI file drawn at 4.8:1, a guess at the paper's unpublished map. Both windows were chosen by
                  `calibrate` to fit the paper's RND and GRD (see [calibration.md](calibration.md)), so those two columns
                  are fitted there, not predicted.
                - **Rectangles and seeds.** The paper does not give its rectangles (except what its prototype shows) or its
                  random draws; ours are in `scenarios/`. With 10 seeds per cell the standard deviations above show how
                  much a single cell can move.
                - **Semantics the paper leaves open**, settled in [docs/model.md](../docs/model.md): both teams plan with
                  the other team as obstacles and their own ignored, an attacker with no path waits where it stands,
                  local repair after `move.repairAfter` phases, contested cells by a seeded draw. Small changes here move
                  the numbers of crowded instances by several attackers.
                - **Bottleneck simulation details**: the vicinity radius, counting the map border as blocked, and the
                  false-bottleneck test are parameters (README, "Strategies"); the paper's exact constants are unknown.
                """);
        return sb.toString();
    }

    /** The lowest mean among {@code strategies} that have a value in the cell, or NaN if none has. */
    private static double bestOf(Map<String, CellStats> stats, String map, String p, String r, List<String> strategies) {
        String best = argBestOf(stats, map, p, r, strategies);
        return best == null ? Double.NaN : stats.get(CellStats.cellKey(map, p, r, best)).mean();
    }

    /** The strategy with the lowest mean in the cell (the first on ties), among those with a value. */
    private static String argBestOf(Map<String, CellStats> stats, String map, String p, String r, List<String> strategies) {
        String best = null;
        double value = Double.POSITIVE_INFINITY;
        for (String s : strategies) {
            CellStats c = stats.get(CellStats.cellKey(map, p, r, s));
            if (c != null && c.mean() < value) {
                value = c.mean();
                best = s;
            }
        }
        return best;
    }

    /** The best of the paper's three strategies in the cell, or null unless all three ran there. */
    private static String argBest(Map<String, CellStats> stats, String map, String p, String r) {
        List<String> paperStrategies = List.of("random", "greedy", "bottleneck");
        for (String s : paperStrategies) {
            if (!stats.containsKey(CellStats.cellKey(map, p, r, s))) {
                return null;
            }
        }
        return argBestOf(stats, map, p, r, paperStrategies);
    }

    private static String paperBest(PaperTables paper, String map, String p, String r) {
        String best = null;
        double value = Double.POSITIVE_INFINITY;
        for (String s : List.of("random", "greedy", "bottleneck")) {
            Optional<Double> v = paper.value(map, p, r, s);
            if (v.isEmpty()) {
                return null;
            }
            if (v.get() < value) {
                value = v.get();
                best = s;
            }
        }
        return best;
    }
}
