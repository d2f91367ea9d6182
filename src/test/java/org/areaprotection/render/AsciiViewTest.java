package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Trajectory;
import org.junit.jupiter.api.Test;

class AsciiViewTest {
    /**
     * Two attackers, two defenders, one step on a 6 x 3 map. Step 1: attacker 0 reaches its target,
     * attacker 1 steps aside; defender 0 steps onto attacker 1's target, defender 1 stays.
     */
    static RunScene scene(List<int[]> groups) {
        GridMap map = GridMap.fromRows("a", "......", ".@@...", "......");
        int[] start = {map.cell(0, 0), map.cell(5, 2), map.cell(3, 0), map.cell(0, 2)};
        int[] afterAttackers = {map.cell(1, 0), map.cell(4, 2), map.cell(3, 0), map.cell(0, 2)};
        int[] afterDefenders = {map.cell(1, 0), map.cell(4, 2), map.cell(4, 0), map.cell(0, 2)};
        Trajectory tr = Trajectory.of(2, 4, start, afterAttackers, afterDefenders);
        int[] targets = {map.cell(1, 0), map.cell(4, 0)};
        int[] goals = {map.cell(4, 0), map.cell(3, 1)};
        return new RunScene(map, targets, goals, groups, tr);
    }

    @Test
    void drawsEachCellsStateAtTheStartAndAfterTheLastStep() {
        RunScene s = scene(List.of(new int[] {s(2, 2), s(3, 1)}));
        assertEquals("""
                step 0/1 arrived 0/2
                a+.d+.
                .@@o..
                d.:..a
                """ + AsciiView.LEGEND + "\n", AsciiView.draw(s, 0));
        assertEquals("""
                step 1/1 arrived 1/2
                .X..D.
                .@@o..
                d.:.a.
                """ + AsciiView.LEGEND + "\n", AsciiView.draw(s, 1));
    }

    private static int s(int x, int y) {
        return y * 6 + x;
    }

    @Test
    void refusesStepsOutsideTheRunAndWideMaps() {
        RunScene s = scene(List.of());
        assertThrows(IllegalArgumentException.class, () -> AsciiView.draw(s, 2));
        assertThrows(IllegalArgumentException.class, () -> AsciiView.draw(s, -1));
        GridMap wide = GridMap.fromRows("w", ".".repeat(AsciiView.MAX_WIDTH + 1));
        Trajectory tr = Trajectory.of(0, 1, new int[] {0});
        RunScene w = new RunScene(wide, new int[0], new int[] {1}, List.of(), tr);
        assertThrows(IllegalArgumentException.class, () -> AsciiView.draw(w, 0));
    }
}
