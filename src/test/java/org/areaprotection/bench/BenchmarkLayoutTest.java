package org.areaprotection.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Cli;

/** The mover bench's tiled layout (no timing here: speed is measured by the {@code bench} command). */
class BenchmarkLayoutTest {
    private static final GridMap BIG = BenchLayouts.largeRandomMap(1024, 0.10, 42);

    @Test
    void tilesKeepEachCrowdAndItsGoalsInsideItsOwnTile() {
        int[][] goals = new int[1][];
        Instance inst = BenchLayouts.tiledInstance(BIG, 12, 150, 7, goals);
        assertEquals(1200, inst.attackers());
        assertEquals(1200, inst.defenders());
        Set<Integer> defenderGoals = new HashSet<>();
        for (int k = 0; k < 12; k++) {
            Set<Integer> tileTargets = new HashSet<>();
            for (int i = k * 100; i < (k + 1) * 100; i++) {
                assertEquals(k, tileOf(inst.attackerStart(i)), "attacker " + i);
                assertEquals(k, tileOf(inst.attackerTarget(i)), "target " + i);
                assertEquals(k, tileOf(inst.defenderStart(i)), "defender " + i);
                tileTargets.add(inst.attackerTarget(i));
            }
            for (int d = k * 100; d < (k + 1) * 100; d++) {
                assertTrue(tileTargets.contains(goals[0][d]), "defender " + d + " is sent to a target of its own tile");
                assertTrue(defenderGoals.add(goals[0][d]), "defender goals are distinct");
            }
        }
        int[][] again = new int[1][];
        Instance same = BenchLayouts.tiledInstance(BIG, 12, 150, 7, again);
        assertArrayEquals(inst.starts(), same.starts());
        assertArrayEquals(goals[0], again[0]);
    }

    @Test
    void aHundredTilesFitTheMapAndMoreDoNot() {
        assertEquals(20_000, BenchLayouts.tiledInstance(BIG, 100, 10, 7, new int[1][]).agents());
        assertThrows(IllegalArgumentException.class, () -> BenchLayouts.tiledInstance(BIG, 101, 10, 7, new int[1][]));
    }

    @Test
    void anUnknownPartIsRefusedWithOneLine() {
        Cli.Outcome o = Cli.run("bench", "--only", "floor");
        assertEquals(2, o.code());
        assertEquals(1, o.errLines().size(), o.err());
        assertTrue(o.err().contains("--only"), o.err());
        assertEquals("", o.out());
    }

    private static int tileOf(int cell) {
        return (cell / BIG.width()) / 100 * 10 + (cell % BIG.width()) / 100;
    }
}
