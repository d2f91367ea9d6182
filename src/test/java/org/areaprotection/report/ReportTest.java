package org.areaprotection.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.areaprotection.experiment.CellStats;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.experiment.RowsForTests;
import org.junit.jupiter.api.Test;

/** Tables, figures and findings from hand-made rows with known statistics. */
class ReportTest {
    private static ResultsCsv.Row row(String map, String placement, String ratio, String strategy, long seed, int arrived, String arrivals) {
        return RowsForTests.row(map, placement, ratio, 100, 100, strategy, seed, 150, arrived, arrivals);
    }

    @Test
    void tableShowsMeanSdAndThePapersValueBesideOurs() {
        List<ResultsCsv.Row> rows = new ArrayList<>();
        int[] greedy = {10, 20, 30};
        int[] random = {40, 40, 40};
        for (int i = 0; i < 3; i++) {
            rows.add(row("orthogonal-rooms", "overlap", "1:1", "greedy", i + 1, greedy[i], ""));
            rows.add(row("orthogonal-rooms", "overlap", "1:1", "random", i + 1, random[i], ""));
        }
        Map<String, CellStats> stats = CellStats.byCell(rows);
        CellStats g = stats.get(CellStats.cellKey("orthogonal-rooms", "overlap", "1:1", "greedy"));
        assertEquals(20.0, g.mean(), 1e-9);
        assertEquals(10.0, g.sd(), 1e-9);
        assertEquals(4.303 * 10 / Math.sqrt(3), g.ci95(), 1e-9);
        String md = Tables.markdown("orthogonal-rooms", List.of("overlap"), List.of("1:1"), List.of("random", "greedy", "bottleneck"),
                stats, PaperTables.load());
        String[] lines = md.split("\n");
        assertEquals("| placement | \\|D\\|:\\|A\\| | random | paper RND | greedy | paper GRD |", lines[0]);
        // the paper's orthogonal rooms, overlap, 1:1: RND 40.4, GRD 49.2; ours: random 40.0 ± 0.0, greedy best
        assertEquals("| overlap | 1:1 | 40.0 ± 0.0 | 40.4 | **20.0 ± 10.0** | 49.2 |", lines[2]);
    }

    @Test
    void sweepFigurePlotsTheMeanPerDistance() {
        List<ResultsCsv.Row> rows = List.of(
                row("empty", "side-by-side@0", "1:1", "greedy", 1, 10, ""),
                row("empty", "side-by-side@0", "1:1", "greedy", 2, 30, ""),
                row("empty", "side-by-side@5", "1:1", "greedy", 1, 50, ""));
        String svg = Figures.sweep(rows, List.of("greedy"), "t", "x");
        assertTrue(svg.startsWith("<svg"));
        assertTrue(svg.contains(">greedy</text>"));
        // two points: (0, 20) and (5, 50); the polyline has exactly two vertices
        String poly = svg.substring(svg.indexOf("<polyline points=\"") + 18);
        poly = poly.substring(0, poly.indexOf('"'));
        assertEquals(2, poly.split(" ").length);
    }

    @Test
    void curveOverTimeCountsArrivalsUpToEachStep() {
        List<ResultsCsv.Row> rows = List.of(row("orthogonal-rooms", "overlap", "1:1", "greedy", 1, 3, "5 5 9"));
        String svg = Figures.overTime(rows, List.of("greedy"), "t");
        String poly = svg.substring(svg.indexOf("<polyline points=\"") + 18);
        poly = poly.substring(0, poly.indexOf('"'));
        String[] pts = poly.split(" ");
        assertEquals(151, pts.length);
        double y0 = Double.parseDouble(pts[0].split(",")[1]);
        double y5 = Double.parseDouble(pts[5].split(",")[1]);
        double y9 = Double.parseDouble(pts[9].split(",")[1]);
        assertEquals(y0, Double.parseDouble(pts[4].split(",")[1]));
        assertTrue(y5 < y0 && y9 < y5, "the curve rises (SVG y grows downwards) at steps 5 and 9");
        assertEquals(y9, Double.parseDouble(pts[150].split(",")[1]));
    }

    @Test
    void findingsAreCheckedOnTheNumbers() {
        List<ResultsCsv.Row> rows = new ArrayList<>();
        for (String map : List.of("orthogonal-rooms", "ruins")) {
            for (String p : List.of("overlap", "separated")) {
                for (String r : List.of("1:1", "1:2", "1:10")) {
                    rows.add(row(map, p, r, "random", 1, 50, ""));
                    rows.add(row(map, p, r, "greedy", 1, 40, ""));
                    rows.add(row(map, p, r, "bottleneck", 1, 10, ""));
                }
            }
        }
        String md = Findings.markdown(CellStats.byCell(rows), List.of(), List.of(), PaperTables.load(), List.of("random", "greedy", "bottleneck"));
        assertTrue(md.contains("*Bottleneck simulation is far ahead on orthogonal rooms and ruins*: **reproduced**. It beat the better of random and greedy in 12 of 12 cells, by 30.0 attackers on average"), md);
        assertTrue(md.contains("*Random is worst on the empty map*: not measured"), md);
    }

    @Test
    void summarySaysWhichDefencesNoAdaptiveAttackerExploits() {
        List<ResultsCsv.Row> rows = new ArrayList<>();
        for (String ratio : List.of("1:1", "1:2", "1:10")) {
            for (long seed = 1; seed <= 2; seed++) {
                // exposed: reassign gets more than fixed in every cell; firm: reassign gets fewer in two of three
                rows.add(RowsForTests.row("m", "p", ratio, "exposed", "fixed", seed, 10));
                rows.add(RowsForTests.row("m", "p", ratio, "exposed", "reassign", seed, 20));
                rows.add(RowsForTests.row("m", "p", ratio, "firm", "fixed", seed, 10));
                rows.add(RowsForTests.row("m", "p", ratio, "firm", "reassign", seed, ratio.equals("1:1") ? 30 : 5));
            }
        }
        String text = Report.summary(rows, "adversarial");
        assertTrue(text.contains("| exposed | 3/3 | +10.0 |"), text);
        assertTrue(text.contains("| firm | 1/3 | +3.3 |"), text);
        assertTrue(text.contains("No adaptive attacker beats `fixed` in most cells against firm: a defence these attackers do not "
                + "exploit; beaten in most cells: exposed (reassign, 3/3)."), text);
        List<ResultsCsv.Row> exposedOnly = rows.stream().filter(r -> r.strategy().equals("exposed")).toList();
        assertTrue(Report.summary(exposedOnly, "adversarial").contains("Every defence is beaten by an adaptive attacker in most cells: "
                + "exposed (reassign, 3/3)."), text);
    }
}
