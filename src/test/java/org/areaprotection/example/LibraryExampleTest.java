package org.areaprotection.example;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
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
import org.areaprotection.testing.RepoFiles;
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

    /** The lines between the markers above are the body of the README's example, which .ci/readme-commands compiles. */
    @Test
    void readmeShowsThisCode() throws Exception {
        String test = Files.readString(RepoFiles.file("src/test/java/org/areaprotection/example/LibraryExampleTest.java"));
        String begin = "// --- README example begins ---\n";
        String here = test.substring(test.indexOf(begin) + begin.length(), test.indexOf("        // --- README example ends ---"));
        String readme = Files.readString(RepoFiles.file("README.md"));
        int open = readme.indexOf("```java\nimport org.areaprotection.Params;");
        assertTrue(open >= 0, "README has no library example starting with its imports");
        String block = readme.substring(open, readme.indexOf("```\n", open + 7));
        assertTrue(block.contains("public class TwoRooms {\n    public static void main(String[] args) {\n" + here + "    }\n}\n"),
                "README's example differs from this test's:\n" + here);
        for (String type : List.of("Params", "GridMap", "Rect", "Instance", "InstanceGenerator", "Placement", "RunResult", "Simulation", "Strategies")) {
            assertTrue(block.contains("import org.areaprotection.") && block.matches("(?s).*import org\\.areaprotection\\.([a-z]+\\.)?" + type + ";.*"),
                    "README's example does not import " + type);
        }
    }
}
