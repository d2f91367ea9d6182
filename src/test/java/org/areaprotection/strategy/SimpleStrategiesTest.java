package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/** Random, greedy and strict greedy on hand-made maps with hand-worked goals. */
class SimpleStrategiesTest {
    private static int[] goals(String strategy, Drawing d, long seed) {
        return Strategies.create(strategy, Params.empty()).allocate(d.view(), new SplittableRandom(seed)).goals();
    }

    // The wall makes target (6,0) 6 moves from defender 0 although it is 2 columns away; (0,0) is 4 moves.
    private static final Drawing GREEDY_VS_STRICT = Drawing.of(
            "t.1.0@t",
            ".....@.",
            ".......");

    @Test
    void greedyTakesDefendersInIndexOrder() {
        // d0 (4,0): (0,0) at 4 beats (6,0) at 6 -> (0,0); d1 (2,0) gets what is left, (6,0) at 8
        Drawing d = GREEDY_VS_STRICT;
        assertArrayEquals(d.cells(0, 0, 6, 0), goals("greedy", d, 1));
    }

    @Test
    void strictGreedyTakesTheClosestPairFirst() {
        // pairs: (d1,(0,0))=2 < (d0,(0,0))=4 < (d0,(6,0))=6 < (d1,(6,0))=8: d1 -> (0,0), then d0 -> (6,0)
        Drawing d = GREEDY_VS_STRICT;
        assertArrayEquals(d.cells(6, 0, 0, 0), goals("strict-greedy", d, 1));
    }

    @Test
    void greedyTieGoesToTheLowerCell() {
        // d0 (2,0) is 2 from both (0,0) and (4,0): the lower cell (0,0); d1 then takes (4,0)
        Drawing d = Drawing.of(
                "t.0.t",
                ".....",
                "..1..");
        assertArrayEquals(d.cells(0, 0, 4, 0), goals("greedy", d, 1));
        assertArrayEquals(d.cells(0, 0, 4, 0), goals("strict-greedy", d, 1));
    }

    @Test
    void strictGreedyTieGoesToTheLowerDefender() {
        // (d0,(1,0)) and (d1,(1,0)) are both 1: d0 wins; d1 takes (2,2) at 2
        Drawing d = Drawing.of(
                "0t1",
                "...",
                "..t");
        assertArrayEquals(d.cells(1, 0, 2, 2), goals("strict-greedy", d, 1));
        // greedy: d0 takes (1,0) at 1, d1 (2,0) takes (2,2) at 2 as well
        assertArrayEquals(d.cells(1, 0, 2, 2), goals("greedy", d, 1));
    }

    @Test
    void defendersBeyondTheTargetsGoNextToTheTargetArea() {
        // one target (3,1); free cells at distance 1 from it in index order: (3,0), (2,1), (4,1), (3,2)
        Drawing d = Drawing.of(
                "0.....",
                "1..t..",
                "2.....");
        // greedy: d0 takes the target, d1 and d2 the two lowest cells at distance 1
        assertArrayEquals(d.cells(3, 1, 3, 0, 2, 1), goals("greedy", d, 1));
        // strict greedy: d1 (distance 3) is closest and takes the target; d0 and d2 in index order
        assertArrayEquals(d.cells(3, 0, 3, 1, 2, 1), goals("strict-greedy", d, 1));
        // random: the first min(n, m) defenders draw targets, here just d0
        assertArrayEquals(d.cells(3, 1, 3, 0, 2, 1), goals("random", d, 7));
    }

    @Test
    void randomIsInjectiveOnTargetsAndReproducibleFromTheSeed() {
        String[] rows = new String[10];
        for (int y = 0; y < 10; y++) {
            rows[y] = y == 0 ? "01234567.." : y >= 8 ? "tttttttttt" : "..........";
        }
        Drawing d = Drawing.of(rows);
        Set<Integer> targets = new HashSet<>();
        for (int t : d.targets()) {
            targets.add(t);
        }
        Set<Integer> everChosen = new HashSet<>();
        Set<String> distinctAllocations = new HashSet<>();
        for (long seed = 1; seed <= 20; seed++) {
            int[] g = goals("random", d, seed);
            assertEquals(8, g.length);
            Set<Integer> seen = new HashSet<>();
            for (int c : g) {
                assertTrue(targets.contains(c), "goal is a target");
                assertTrue(seen.add(c), "two defenders share a goal for seed " + seed);
                everChosen.add(c);
            }
            assertArrayEquals(g, goals("random", d, seed), "same seed, same goals");
            distinctAllocations.add(java.util.Arrays.toString(g));
        }
        assertEquals(20, distinctAllocations.size(), "20 seeds give 20 different draws of 8 of 20 targets");
        assertEquals(targets, everChosen, "every target is drawn by some seed");
    }

    @Test
    void greedyIgnoresTheGenerator() {
        Drawing d = GREEDY_VS_STRICT;
        assertArrayEquals(goals("greedy", d, 1), goals("greedy", d, 99));
        assertArrayEquals(goals("strict-greedy", d, 1), goals("strict-greedy", d, 99));
        assertFalse(goals("greedy", d, 1)[0] == goals("strict-greedy", d, 1)[0]);
    }
}
