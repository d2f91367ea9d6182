package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.strategy.Strategies;
import org.areaprotection.testing.Drawing;
import org.junit.jupiter.api.Test;

/** Review defects: internals callers could write into, and a validator that allocated per moving agent. */
class SharedInternalsTest {
    @Test
    void writingIntoADistanceFieldDoesNotChangeLaterQueries() {
        GridMap map = GridMap.fromRows("row", ".....");
        int[] field = map.distances().to(4);
        assertEquals(4, field[0]);
        field[0] = 99;
        assertEquals(4, map.distances().between(0, 4));
        assertEquals(4, map.distances().between(0, 4));
    }

    @Test
    void aResultsArraysCannotBeChangedInPlace() {
        Instance inst = Drawing.of("a...t", "d....").instance(6);
        RunResult r = new Simulation(inst, Strategies.create("greedy", Params.empty()), 1).run();
        int arrival = r.arrivalStep()[0];
        int cell = r.finalCells()[0];
        assertEquals(4, arrival);
        r.arrivalStep()[0] = 77;
        r.finalCells()[0] = 77;
        assertEquals(arrival, r.arrivalStep()[0]);
        assertEquals(cell, r.finalCells()[0]);
        assertEquals(1, r.arrivedBy(4));
    }

    @Test
    void internalsAreNotPublic() throws Exception {
        assertFalse(Modifier.isPublic(Trajectory.class.getDeclaredMethod("add", int[].class).getModifiers()), "Trajectory.add");
        for (String name : List.of("org.areaprotection.move.LraStarMover", "org.areaprotection.move.LazyDistances")) {
            assertFalse(Modifier.isPublic(Class.forName(name).getModifiers()), name);
        }
        assertTrue(Modifier.isPublic(Trajectory.class.getModifiers()));
    }

    @Test
    void checkingAValidPhaseAllocatesNothing() {
        // 20 agents walking right along a wide corridor, one phase after another
        GridMap map = GridMap.fromRows("corridor", ".".repeat(40), ".".repeat(40));
        int m = 10;
        int[] attackerStarts = new int[m];
        int[] targets = new int[m];
        int[] defenderStarts = new int[m];
        for (int i = 0; i < m; i++) {
            attackerStarts[i] = map.cell(i, 0);
            targets[i] = map.cell(39 - i, 0);
            defenderStarts[i] = map.cell(i, 1);
        }
        Instance inst = new Instance(map, attackerStarts, targets, defenderStarts, 10);
        RunValidator v = new RunValidator(inst);
        int[] before = inst.starts();
        int[] afterAttackers = before.clone();
        for (int i = 0; i < m; i++) {
            afterAttackers[i] += 1;
        }
        int[] afterDefenders = afterAttackers.clone();
        for (int i = m; i < 2 * m; i++) {
            afterDefenders[i] += 1;
        }
        List<String> problems = new ArrayList<>();
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        for (int warm = 0; warm < 2000; warm++) {
            v.checkPhase(1, before, afterAttackers, problems);
            v.checkPhase(2, afterAttackers, afterDefenders, problems);
        }
        long id = Thread.currentThread().getId();
        long start = bean.getThreadAllocatedBytes(id);
        for (int i = 0; i < 10_000; i++) {
            v.checkPhase(1, before, afterAttackers, problems);
            v.checkPhase(2, afterAttackers, afterDefenders, problems);
        }
        long bytes = bean.getThreadAllocatedBytes(id) - start;
        assertArrayEquals(new Object[0], problems.toArray());
        // 20,000 phases with 10 moving agents each: a string per agent would be megabytes
        assertTrue(bytes < 20_000, bytes + " bytes allocated in 20,000 checked phases");
        v.release();
    }
}
