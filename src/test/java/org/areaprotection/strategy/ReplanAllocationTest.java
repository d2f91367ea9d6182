package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;
import java.util.Map;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Simulation;
import org.junit.jupiter.api.Test;

/**
 * multi-stage replans during the run; a replan must reuse the planner's per-cell buffers instead of
 * allocating about twenty O(cells) arrays each time (4.4 GB per run on the whole dark forest before).
 */
class ReplanAllocationTest {
    @Test
    void replanningEveryStepAllocatesFarLessThanAnArrayPerCellPerReplan() {
        int side = 160;
        boolean[] passable = new boolean[side * side];
        java.util.Arrays.fill(passable, true);
        for (int y = 20; y < side - 20; y++) {
            passable[y * side + side / 2] = y % 40 == 0; // a wall with a few doors
        }
        GridMap map = new GridMap("walled", side, side, passable);
        Placement p = new Placement(new Rect(0, 0, 19, 19), new Rect(100, 60, 119, 79), new Rect(140, 140, 159, 159));
        Instance inst = InstanceGenerator.generate(map, p, 20, 20, 60, 3);
        Params every = Params.of(Map.of("multi-stage.every", "1"));
        new Simulation(inst, Strategies.create("multi-stage", every), 1).run(); // warm: distance fields, pools
        com.sun.management.ThreadMXBean bean = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        long before = bean.getThreadAllocatedBytes(id);
        new Simulation(inst, Strategies.create("multi-stage", every), 1).run();
        long bytes = bean.getThreadAllocatedBytes(id) - before;
        long intArrays = bytes / (4L * map.cells());
        // 60 replans: the planner's buffers once (about 30 int arrays of the map's size), then what plans decide
        assertTrue(intArrays < 80, bytes + " bytes, " + intArrays + " int arrays of the map's size, in one run");
    }
}
