package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.junit.jupiter.api.Test;

/** Every scenario file shipped in scenarios/: its cells hold their agents and every trip fits the steps. */
class ScenarioFilesTest {
    static List<Path> files() throws IOException {
        try (Stream<Path> s = Files.list(Path.of("scenarios"))) {
            return s.filter(p -> p.toString().endsWith(".scenario")).sorted().toList();
        }
    }

    @Test
    void theFourFilesExistWithThePapersMatrix() throws IOException {
        assertTrue(files().stream().map(p -> p.getFileName().toString()).toList().containsAll(List.of("empty-opposite.scenario",
                "empty-side-by-side.scenario", "paper.scenario", "single-orthogonal-rooms.scenario")));
        Scenario paper = Scenario.load(Path.of("scenarios/paper.scenario"));
        assertEquals(List.of("orthogonal-rooms", "ruins", "waterfront", "dark-forest"), paper.mapNames());
        assertEquals(List.of("overlap", "separated"), paper.placements());
        assertEquals(List.of(new Ratio(1, 1), new Ratio(1, 2), new Ratio(1, 10)), paper.ratios());
        assertEquals(10, paper.seeds().length);
        assertEquals(24, paper.cells().size());
        assertEquals(List.of("random", "greedy", "bottleneck", "min-cut", "multi-stage"), paper.strategies());
        assertEquals(24 * 10 * 5, paper.runs());
        assertEquals(List.of(100, 50, 10), paper.cells("dark-forest", "separated").stream().map(Cell::defenders).toList());
        for (Cell c : paper.cells()) {
            assertEquals(100, c.attackers());
            assertEquals(150, c.steps());
        }
        Scenario side = Scenario.load(Path.of("scenarios/empty-side-by-side.scenario"));
        assertEquals(17, side.cells().size());
        assertEquals("side-by-side@80", side.cells().get(16).placementLabel());
        assertEquals(new Rect(88, 18, 102, 32), side.cells().get(16).areas().targets());
        assertEquals(new Rect(0, 10, 14, 24), side.cells().get(16).areas().attackers());
        Scenario opposite = Scenario.load(Path.of("scenarios/empty-opposite.scenario"));
        Cell far = opposite.cell("empty", "opposite@50", new Ratio(1, 1));
        assertEquals(new Rect(2, 17, 16, 31), far.areas().attackers());
        assertEquals(new Rect(132, 17, 146, 31), far.areas().defenders());
        assertEquals(new Rect(67, 17, 81, 31), far.areas().targets());
    }

    @Test
    void everyCellHoldsItsAgentsAndEveryTripFitsTheSteps() throws IOException {
        for (Path f : files()) {
            Scenario s = Scenario.load(f);
            Map<String, Integer> longest = new HashMap<>();
            for (Cell c : s.cells()) {
                for (long seed : s.seeds()) {
                    Instance inst = c.instance(seed);
                    assertEquals(c.attackers(), inst.attackers());
                    assertEquals(c.defenders(), inst.defenders());
                    assertInside(c.map(), c.areas().attackers(), inst.attackerStarts());
                    assertInside(c.map(), c.areas().defenders(), inst.defenderStarts());
                    assertInside(c.map(), c.areas().targets(), inst.attackerTargets());
                }
                String key = c.mapName() + " " + c.placementLabel();
                int worst = longest.computeIfAbsent(key, k -> longestTrip(c.map(), c.areas().attackers(), c.areas().targets()));
                // every attacker start (any free cell of its rectangle) reaches every target cell in time
                assertTrue(worst <= c.steps(), f + " " + key + ": a trip of " + worst + " steps > " + c.steps());
            }
        }
    }

    /** The largest shortest-path distance from a free cell of {@code from} to a free cell of {@code to}. */
    static int longestTrip(GridMap map, Rect from, Rect to) {
        int worst = 0;
        int[] starts = from.freeCells(map);
        for (int t : to.freeCells(map)) {
            int[] field = DistanceFields.bfs(map, t, new int[map.cells()], new int[map.cells()]);
            for (int a : starts) {
                worst = Math.max(worst, field[a]); // UNREACHABLE is Integer.MAX_VALUE and fails the check
            }
        }
        return worst;
    }

    private static void assertInside(GridMap map, Rect r, int[] cells) {
        Set<Integer> seen = new HashSet<>();
        for (int c : cells) {
            assertTrue(r.contains(map.x(c), map.y(c)) && map.isPassable(c), map.format(c) + " outside " + r);
            assertTrue(seen.add(c));
        }
    }
}
