package org.areaprotection.example;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;

/** The README's library example, compiled and run as it stands there (only the public API is used). */
class LibraryExampleTest {
    @Test
    void readmeExample() {
        // --- README example begins ---
        GridMap map = GridMap.fromRows("two-rooms",
                "@@@@@@@@@@@@@",
                "@.....@.....@",
                "@...........@",
                "@.....@.....@",
                "@@@@@@@@@@@@@");
        Placement placement = new Placement(
                new Rect(1, 1, 5, 3),   // attackers start in the left room
                new Rect(7, 1, 11, 3),  // defenders start in the right room
                new Rect(7, 1, 11, 3)); // the targets lie in the right room too
        Instance instance = InstanceGenerator.generate(map, placement, 5, 3, 40, 42L);
        RunResult result = new Simulation(instance, Strategies.create("greedy", Params.empty()), 42L)
                .recording(true)
                .run();
        System.out.println(result.summaryLine());       // result arrived=K attackers=5 defenders=3 steps=40
        System.out.println(result.arrivedBy(20));       // arrivals after 20 steps
        // --- README example ends ---
        assertEquals(List.of(), RunValidator.check(instance, result.trajectory()));
        assertTrue(result.arrived() >= 0 && result.arrived() <= 5);
        assertEquals(result.summaryLine(), "result arrived=" + result.arrived() + " attackers=5 defenders=3 steps=40");
    }
}
