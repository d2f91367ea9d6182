package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.junit.jupiter.api.Test;

/** Generation is a pure function of (scenario, cell, seed). */
class GenerationTest {
    private static final Path PAPER = Path.of("scenarios/paper.scenario");

    @Test
    void sameCellAndSeedGiveTheSameInstanceWhateverCameBefore() {
        Scenario a = Scenario.load(PAPER);
        Scenario b = Scenario.load(PAPER);
        Instance first = a.instance("ruins", "separated", new Ratio(1, 2), 7);
        // a different history: other cells and seeds drawn first, from a separately parsed scenario
        for (Cell c : b.cells()) {
            c.instance(3);
        }
        Instance again = b.instance("ruins", "separated", new Ratio(1, 2), 7);
        assertSame(first, again);
        assertSame(first, a.instance("ruins", "separated", new Ratio(1, 2), 7));
    }

    @Test
    void otherSeedsAndOtherCellsGiveOtherInstances() {
        Scenario s = Scenario.load(PAPER);
        Instance seven = s.instance("dark-forest", "overlap", new Ratio(1, 1), 7);
        Instance eight = s.instance("dark-forest", "overlap", new Ratio(1, 1), 8);
        assertFalse(Arrays.equals(seven.attackerStarts(), eight.attackerStarts()));
        assertFalse(Arrays.equals(seven.attackerTargets(), eight.attackerTargets()));
        Instance separated = s.instance("dark-forest", "separated", new Ratio(1, 1), 7);
        assertFalse(Arrays.equals(seven.defenderStarts(), separated.defenderStarts()));
    }

    @Test
    void aCellDrawsWhatTheGeneratorDrawsFromItsRectangles() {
        // so `run --scenario` and `run` with the same rectangles as flags play the same instance
        Scenario s = Scenario.load(PAPER);
        Cell c = s.cell("waterfront", "separated", new Ratio(1, 10));
        Instance direct = InstanceGenerator.generate(c.map(), c.areas(), 100, 10, 150, 5);
        assertSame(direct, c.instance(5));
        assertTrue(c.instance(5).defenders() == 10);
    }

    private static void assertSame(Instance x, Instance y) {
        assertArrayEquals(x.attackerStarts(), y.attackerStarts());
        assertArrayEquals(x.attackerTargets(), y.attackerTargets());
        assertArrayEquals(x.defenderStarts(), y.defenderStarts());
        assertTrue(x.steps() == y.steps());
    }
}
