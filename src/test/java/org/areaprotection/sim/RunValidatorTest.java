package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/** The validator must catch each kind of broken run. */
class RunValidatorTest {
    // attacker 0 at (0,0) aims at (3,0); defender 0 at (0,1)
    private final Instance inst = Drawing.of(
            "a..t",
            "d...").instance(2);
    private final int w = 4;

    private Trajectory of(int[]... frames) {
        Trajectory t = new Trajectory(1, 2, frames.length);
        for (int[] f : frames) {
            t.add(f);
        }
        return t;
    }

    private static String only(List<String> problems) {
        assertEquals(1, problems.size(), problems.toString());
        return problems.get(0);
    }

    @Test
    void aValidRunPasses() {
        Trajectory t = of(new int[] {0, w}, new int[] {1, w}, new int[] {1, w + 1}, new int[] {2, w + 1}, new int[] {2, w + 2});
        assertEquals(List.of(), RunValidator.check(inst, t));
    }

    @Test
    void catchesEachBrokenRule() {
        int[] start = {0, w};
        assertTrue(only(RunValidator.check(inst, of(start, new int[] {2, w}))).contains("jumped"));
        assertTrue(only(RunValidator.check(inst, of(start, new int[] {0, w + 1}))).contains("moved in the attackers' phase"));
        assertTrue(only(RunValidator.check(inst, of(start, start, new int[] {1, w}))).contains("moved in the defenders' phase"));
        assertTrue(RunValidator.check(inst, of(start, new int[] {w, w})).get(0).contains("two agents on (0,1)"));
        assertTrue(only(RunValidator.check(inst, of(new int[] {1, w}))).contains("frame 0: agent 0"));
        // a swap needs two agents of one team: two attackers side by side
        Instance pair = Drawing.of("aa", "tt").instance(1);
        Trajectory swap = new Trajectory(2, 2, 2);
        swap.add(new int[] {0, 1});
        swap.add(new int[] {1, 0});
        assertTrue(only(RunValidator.check(pair, swap)).contains("swapped"));
        // an attacker that arrived and then leaves
        Trajectory leave = of(start, new int[] {1, w}, new int[] {1, w}, new int[] {2, w}, new int[] {2, w},
                new int[] {3, w}, new int[] {3, w}, new int[] {2, w});
        assertTrue(RunValidator.check(inst.withSteps(3), leave).stream().anyMatch(p -> p.contains("left its target")));
        // onto an obstacle
        Instance walled = Drawing.of("a@t", "d..").instance(1);
        assertTrue(RunValidator.check(walled, of(new int[] {0, 3}, new int[] {1, 3})).stream().anyMatch(p -> p.contains("obstacle")));
    }
}
