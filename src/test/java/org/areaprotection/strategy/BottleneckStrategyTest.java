package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;

/**
 * Bottleneck simulation on hand-made maps. Each expected goal is worked out in the comment next to it
 * from the rules in {@link BottleneckStrategy}: the door is found, its cells go to the nearest free
 * defenders (smallest distance first, ties to the lower defender), the rest draw random targets.
 */
class BottleneckStrategyTest {
    private static Allocation allocate(Drawing d, Params p, long seed) {
        return Strategies.create("bottleneck", p).allocate(d.view(), new SplittableRandom(seed));
    }

    /** Two rooms; the wall in row 5 has a door of the given width starting at column 6. */
    private static Drawing doorOfWidth(int width) {
        String wall = "@@@@@@" + ".".repeat(width) + "@".repeat(9 - width);
        return Drawing.of(
                "...............",
                ".aaaaaaaaaaaaa.",
                "...............",
                "...............",
                "...............",
                wall,
                "...............",
                "...............",
                "...0.1.2.3.4...",
                "...............",
                ".ttttttttttttt.");
    }

    private static void assertLeftoversOnDistinctTargets(Drawing d, int[] goals, int... leftovers) {
        Set<Integer> targets = new HashSet<>();
        for (int t : d.targets()) {
            targets.add(t);
        }
        Set<Integer> seen = new HashSet<>();
        for (int g : goals) {
            assertTrue(seen.add(g), "goals are injective");
        }
        for (int k : leftovers) {
            assertTrue(targets.contains(goals[k]), "leftover defender " + k + " is on a target");
        }
    }

    private static boolean mentions(Allocation a, String text) {
        return a.explanation().stream().anyMatch(l -> l.contains(text));
    }

    @Test
    void doorOfWidthOneTakesOneDefender() {
        // door (6,5); d1 (5,8) and d2 (7,8) are both 4 away: the lower defender, d1
        Drawing d = doorOfWidth(1);
        Allocation a = allocate(d, Params.empty(), 1);
        assertEquals(1, a.groups().size());
        assertArrayEquals(d.cells(6, 5), a.groups().get(0));
        assertEquals(d.cell(6, 5), a.goal(1));
        assertLeftoversOnDistinctTargets(d, a.goals(), 0, 2, 3, 4);
        assertTrue(mentions(a, "stop: every estimated path is cut"), a.explanation().toString());
    }

    @Test
    void doorOfWidthTwoTakesTwoDefenders() {
        // door (6,5) (7,5): (d2,(7,5)) = 3 first; then (6,5): d1 (5,8) at 4 beats d3 (9,8) at 6
        Drawing d = doorOfWidth(2);
        Allocation a = allocate(d, Params.empty(), 1);
        assertEquals(1, a.groups().size());
        assertArrayEquals(d.cells(6, 5, 7, 5), sorted(a.groups().get(0)));
        assertEquals(d.cell(7, 5), a.goal(2));
        assertEquals(d.cell(6, 5), a.goal(1));
        assertLeftoversOnDistinctTargets(d, a.goals(), 0, 3, 4);
    }

    @Test
    void doorOfWidthThreeTakesThreeDefenders() {
        // door (6,5) (7,5) (8,5): (d2,(7,5)) = 3; then (d1,(6,5)) = 4 and (d3,(8,5)) = 4, d1 first
        Drawing d = doorOfWidth(3);
        Allocation a = allocate(d, Params.empty(), 1);
        assertEquals(1, a.groups().size());
        assertArrayEquals(d.cells(6, 5, 7, 5, 8, 5), sorted(a.groups().get(0)));
        assertEquals(d.cell(6, 5), a.goal(1));
        assertEquals(d.cell(7, 5), a.goal(2));
        assertEquals(d.cell(8, 5), a.goal(3));
        assertLeftoversOnDistinctTargets(d, a.goals(), 0, 4);
    }

    @Test
    void theDoorIsFoundForEverySeed() {
        for (int width = 1; width <= 3; width++) {
            Drawing d = doorOfWidth(width);
            for (long seed = 1; seed <= 10; seed++) {
                Allocation a = allocate(d, Params.empty(), seed);
                assertEquals(1, a.groups().size(), "width " + width + " seed " + seed);
                assertEquals(width, a.groups().get(0).length, "width " + width + " seed " + seed);
            }
        }
    }

    @Test
    void blindAlleyNextToTheBusiestVertexIsRejected() {
        // The attackers' paths run straight along row 7 (start and target in that row: the only shortest
        // paths), so every cell (1..14,7) is on both. The defenders' centroid (6,4.5) makes (6,7) the
        // busiest vertex. At radius 1 it sees (5,8) and (7,8), joined only below the square: a blind alley
        // whose mouth (6,8) no path uses, so it is rejected. Next is (5,7) (tied with (7,7), lower cell);
        // with (6,8) now counted as wall the alley is one obstacle, and at radius 6 the square reaches the
        // wall in column 11: its door (11,7) cuts both paths. d1 (6,5) is 7 from it, d0 (6,4) is 8.
        Drawing d = Drawing.of(
                "...........@....",
                "...........@....",
                "...........@....",
                "...........@....",
                "......0....@....",
                "......1....@....",
                "...........@....",
                "aa............tt",
                ".....@.@...@....",
                ".....@@@...@....",
                "...........@....",
                "...........@....",
                "...........@....",
                "...........@....",
                "...........@....");
        Allocation a = allocate(d, Params.empty(), 1);
        List<String> lines = a.explanation();
        assertTrue(mentions(a, "rejected (6,8) [1 cell] grown from vertex (6,7)"), lines.toString());
        assertTrue(mentions(a, "(false bottleneck)"), lines.toString());
        assertTrue(mentions(a, "bottleneck 1: (11,7) [1 cell] grown from vertex (5,7)"), lines.toString());
        assertEquals(1, a.groups().size());
        assertArrayEquals(d.cells(11, 7), a.groups().get(0));
        assertEquals(d.cell(11, 7), a.goal(1));
        assertLeftoversOnDistinctTargets(d, a.goals(), 0);

        // without the test the alley's mouth is taken: the paper's basic form
        Allocation basic = allocate(d, Params.empty().with("bottleneck.rejectFalse=false"), 1);
        assertArrayEquals(d.cells(6, 8), basic.groups().get(0));
    }

    @Test
    void twoDoorsFarApartAreBothFound() {
        // Blocking the first door found lengthens the paths through it (they turn to the other door);
        // blocking the second then cuts every path. Whichever comes first: (5,6) goes to d0 (5,9) at 3
        // (d2 is 14 away, d1 24); (26,6) goes to d1 (21,9) at 8 (d2 is 15 away, d0 24). d2 draws a target.
        Drawing d = Drawing.of(
                "...............................",
                "...............................",
                "...aaaaa..............aaaaa....",
                "...............................",
                "...............................",
                "...............................",
                "@@@@@.@@@@@@@@@@@@@@@@@@@@.@@@@",
                "...............................",
                "...............................",
                ".....0...............1.........",
                "...............2...............",
                "...............................",
                "...............................",
                "..ttttt...............ttttt....");
        for (long seed = 1; seed <= 10; seed++) {
            Allocation a = allocate(d, Params.empty(), seed);
            assertEquals(2, a.groups().size(), "seed " + seed + ": " + a.explanation());
            assertEquals(d.cell(5, 6), a.goal(0), "seed " + seed);
            assertEquals(d.cell(26, 6), a.goal(1), "seed " + seed);
            assertLeftoversOnDistinctTargets(d, a.goals(), 2);
            assertTrue(mentions(a, "stop: every estimated path is cut"), a.explanation().toString());
        }
    }

    @Test
    void aBottleneckWiderThanTheFreeDefendersEndsTheLoop() {
        // the width-3 door needs 3 defenders; with 2 the loop stops and both draw random targets
        Drawing d = Drawing.of(
                "...............",
                ".aaaaaaaaaaaaa.",
                "...............",
                "...............",
                "...............",
                "@@@@@@...@@@@@@",
                "...............",
                "...............",
                ".....0.1.......",
                "...............",
                ".ttttttttttttt.");
        Allocation a = allocate(d, Params.empty(), 1);
        assertEquals(0, a.groups().size());
        assertTrue(mentions(a, "needs 3 defenders but only 2 are free"), a.explanation().toString());
        assertLeftoversOnDistinctTargets(d, a.goals(), 0, 1);
    }

    @Test
    void corridorAlongTheMapEdgeIsFoundOnlyWithTheBorderBlocked() {
        // Row 0 is a corridor between the map's top edge and the wall in row 1. With the border
        // counted as blocked it is a bottleneck one cell wide; the prototype's clipped square sees one
        // wall and nothing else, and with stopAtFirstMiss it gives up at the first vertex.
        Drawing d = Drawing.of(
                "aa...........tt",
                "@@@@@@@@@@@@@..",
                "......0........",
                "......1........");
        Allocation blocked = allocate(d, Params.empty(), 1);
        assertEquals(1, blocked.groups().size(), blocked.explanation().toString());
        assertEquals(1, blocked.groups().get(0).length);
        int held = blocked.groups().get(0)[0];
        assertEquals(0, d.map().y(held), "the bottleneck is a corridor cell");
        Allocation prototype = allocate(d, Params.empty().with("bottleneck.borderBlocked=false")
                .with("bottleneck.stopAtFirstMiss=true"), 1);
        assertEquals(0, prototype.groups().size(), prototype.explanation().toString());
        assertTrue(mentions(prototype, "stop: no bottleneck within radius 15 of vertex"), prototype.explanation().toString());
    }

    @Test
    void sameSeedSameAllocationAndAnotherSeedAnotherGuess() {
        Drawing d = doorOfWidth(2);
        Allocation a = allocate(d, Params.empty(), 5);
        Allocation b = allocate(d, Params.empty(), 5);
        assertArrayEquals(a.goals(), b.goals());
        assertEquals(a.explanation(), b.explanation());
        Set<String> leftovers = new HashSet<>();
        for (long seed = 1; seed <= 10; seed++) {
            leftovers.add(Arrays.toString(allocate(d, Params.empty(), seed).goals()));
        }
        assertNotEquals(1, leftovers.size(), "the leftover defenders' targets come from the generator");
    }

    @Test
    void radiusLimitsTheVicinity() {
        // No square of radius 1 holds both (5,5) and (9,5), the walls beside the width-3 door: every
        // vertex is skipped. Radius 2 around the door's middle (7,5) holds both.
        Drawing d = doorOfWidth(3);
        Allocation one = allocate(d, Params.empty().with("bottleneck.radius=1"), 1);
        assertEquals(0, one.groups().size(), one.explanation().toString());
        assertTrue(mentions(one, "without a bottleneck within radius 1 skipped"), one.explanation().toString());
        assertTrue(mentions(one, "stop: no vertex on the estimated paths is left to try"), one.explanation().toString());
        Allocation two = allocate(d, Params.empty().with("bottleneck.radius=2"), 1);
        assertEquals(1, two.groups().size(), two.explanation().toString());
        assertArrayEquals(d.cells(6, 5, 7, 5, 8, 5), sorted(two.groups().get(0)));
    }

    private static int[] sorted(int[] a) {
        int[] c = a.clone();
        Arrays.sort(c);
        return c;
    }
}
