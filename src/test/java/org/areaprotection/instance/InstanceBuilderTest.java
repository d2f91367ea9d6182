package org.areaprotection.instance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.junit.jupiter.api.Test;

class InstanceBuilderTest {
    // 5 columns x 3 rows; (1,1) is an obstacle
    private final GridMap map = GridMap.fromRows("t", ".....", ".@...", ".....");

    @Test
    void buildsCellsInCoordinateOrderXColumnYRow() {
        Instance inst = new InstanceBuilder(map).steps(9)
                .attacker(0, 0, 4, 2)
                .defender(2, 0)
                .attacker(3, 1, 0, 2)
                .build();
        assertEquals(2, inst.attackers());
        assertEquals(1, inst.defenders());
        assertEquals(9, inst.steps());
        assertArrayEquals(new int[] {0, 8}, inst.attackerStarts());      // (0,0), (3,1)
        assertArrayEquals(new int[] {14, 10}, inst.attackerTargets());   // (4,2), (0,2)
        assertArrayEquals(new int[] {2}, inst.defenderStarts());         // (2,0)
        assertEquals(InstanceBuilder.DEFAULT_STEPS, new InstanceBuilder(map).build().steps());
    }

    @Test
    void eachRuleBrokenInCodeIsAnIllegalArgument() {
        assertEquals("attacker 0's start (5,0) is off the 5 x 3 map (x in 0..4, y in 0..2)",
                assertThrows(IllegalArgumentException.class, () -> new InstanceBuilder(map).attacker(5, 0, 0, 2).build()).getMessage());
        assertEquals("defender 0's start (1,1) is an obstacle",
                assertThrows(IllegalArgumentException.class, () -> new InstanceBuilder(map).defender(1, 1).build()).getMessage());
        assertEquals("defender 0's start (2,0) is also the start of attacker 0",
                assertThrows(IllegalArgumentException.class,
                        () -> new InstanceBuilder(map).attacker(2, 0, 4, 2).defender(2, 0).build()).getMessage());
        assertEquals("attacker 1's target (4,2) is also the target of attacker 0 (targets must be distinct)",
                assertThrows(IllegalArgumentException.class,
                        () -> new InstanceBuilder(map).attacker(0, 0, 4, 2).attacker(1, 0, 4, 2).build()).getMessage());
        assertEquals("defender 0's start (4,2) lies on the target of attacker 0",
                assertThrows(IllegalArgumentException.class,
                        () -> new InstanceBuilder(map).attacker(0, 0, 4, 2).defender(4, 2).build()).getMessage());
        assertEquals("attacker 1's target (3,0) lies on the start of defender 0",
                assertThrows(IllegalArgumentException.class,
                        () -> new InstanceBuilder(map).attacker(0, 0, 4, 2).defender(3, 0).attacker(1, 0, 3, 0).build()).getMessage());
        assertEquals("attacker 0's target (0,0) lies on the start of the same attacker",
                assertThrows(IllegalArgumentException.class, () -> new InstanceBuilder(map).attacker(0, 0, 0, 0).build()).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new InstanceBuilder(map).steps(-1));
    }

    @Test
    void agentsFromAFileNameFileLineColumnAndTheOtherLine() {
        InstanceBuilder b = new InstanceBuilder(map)
                .attacker(0, 0, 4, 2, "f.txt", 3, 10, 16)
                .attacker(1, 0, 4, 2, "f.txt", 4, 10, 16);
        InputException e = assertThrows(InputException.class, b::build);
        assertEquals("f.txt:4:16: attacker 1's target (4,2) is also the target of attacker 0 (line 3) (targets must be distinct)",
                e.getMessage());
        InstanceBuilder other = new InstanceBuilder(map)
                .attacker(0, 0, 4, 2, "a.scen", 2, 5, 9)
                .defender(0, 0, "d.scen", 7, 5);
        assertEquals("d.scen:7:5: defender 0's start (0,0) is also the start of attacker 0 (a.scen line 2)",
                assertThrows(InputException.class, other::build).getMessage());
    }
}
