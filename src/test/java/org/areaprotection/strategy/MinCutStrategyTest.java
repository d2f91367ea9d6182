package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Collectors;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.PlanFile;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.RunValidator;
import org.areaprotection.sim.Simulation;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Drawing;
import org.areaprotection.testing.Cli;

/** min-cut on drawn maps with known answers, and whole runs checked by the validator. */
class MinCutStrategyTest {

    static Allocation allocate(Drawing s, int margin) {
        return new MinCutStrategy(margin).allocate(s.view(), new SplittableRandom(1));
    }

    static int[] sorted(int... cells) {
        int[] c = cells.clone();
        Arrays.sort(c);
        return c;
    }

    static String text(Allocation a) {
        return String.join("\n", a.explanation());
    }

    @Test
    void twoOneCellDoorsThatAreTheOnlyCutAreExactlyTheCellsHeld() {
        Drawing s = Drawing.of(
                "@@@@@@@@@@@@@@@",
                "@a......@.....@",
                "@a.......d..t.@",
                "@a......@..t..@",
                "@a......@...t.@",
                "@a.......d....@",
                "@a......@.....@",
                "@@@@@@@@@@@@@@@");
        Allocation a = allocate(s, 0);
        int door1 = s.cell(8, 2);
        int door2 = s.cell(8, 5);
        assertArrayEquals(new int[] {door1, door2}, a.goals(), text(a)); // each defender to the door beside it
        assertEquals(2, a.groups().size());
        assertArrayEquals(new int[] {door1}, a.groups().get(0));
        assertArrayEquals(new int[] {door2}, a.groups().get(1));
        assertTrue(text(a).contains("sealing all 3 targets the attackers can reach takes a cut of 2 cells"), text(a));
    }

    @Test
    void aDefenderBeyondTheCutBacksUpATargetInside() {
        Drawing s = Drawing.of(
                "@@@@@@@@@@@@@@@",
                "@a......@.....@",
                "@a.......d..t.@",
                "@a......@..t..@",
                "@a......@...t.@",
                "@a.......d....@",
                "@a......@..d..@",
                "@@@@@@@@@@@@@@@");
        Allocation a = allocate(s, 0);
        assertEquals(s.cell(8, 2), a.goal(0));
        assertEquals(s.cell(8, 5), a.goal(1));
        assertEquals(s.cell(11, 3), a.goal(2), text(a)); // nearest sealed target, 3 moves like (12,4), lower cell
        assertTrue(text(a).contains("sealed target (second line)"));
    }

    private static final String[] RACE = {
            "@@@@@@@@@@@@@@@@@@@@",
            "@aa.@.......@......@",
            "@aa.........@....dd@",
            "@aa.@..............@",
            "@...@..............@",
            "@...@.......@.t.t.t@",
            "@@@@@@@@@@@@@@@@@@@@"};

    @Test
    void aDoorTheAttackersReachFirstIsNotChosen() {
        // The one-cell door (4,2) alone would seal everything, but the attackers are 2 moves from it and
        // the defenders 15: they hold the two-cell door (12,3)-(12,4), which they reach in 6 and 7 moves
        // against the attackers' 11 and 12, rather than the three targets.
        Drawing s = Drawing.of(RACE);
        int doorA = s.cell(4, 2);
        Allocation a = allocate(s, 0);
        assertArrayEquals(sorted(s.cell(12, 3), s.cell(12, 4)), sorted(a.goals()), text(a));
        assertFalse(Arrays.stream(a.goals()).anyMatch(g -> g == doorA));
        // Control: defenders allowed to be 20 steps late take the cheaper door.
        Allocation late = allocate(s, -20);
        assertTrue(Arrays.stream(late.goals()).anyMatch(g -> g == doorA), text(late));
        assertArrayEquals(new int[] {doorA}, late.groups().get(0));
        assertTrue(text(late).contains("takes a cut of 1 cell;"), text(late));
    }

    private static final String[] ROOMS3 = {
            "@@@@@@@@@@@@@",
            "@t.t@t.t@t.t@",
            "@...@...@...@",
            "@@.@@@.@@@.@@",
            "@...d...d...@",
            "@...........@",
            "@...........@",
            "@...........@",
            "@aaaaaaaaaaa@",
            "@@@@@@@@@@@@@"};

    @Test
    void withTooFewDefendersForAnyCutItSealsTheTargetsItCanAndSaysSo() {
        Drawing s = Drawing.of(ROOMS3);
        Allocation a = allocate(s, 0);
        // Three rooms behind one-cell doors, two defenders: the two rooms whose targets are nearest
        // (all at 6 moves; lower cells first) are sealed at their doors, the third stays open.
        assertArrayEquals(sorted(s.cell(2, 3), s.cell(6, 3)), sorted(a.goals()), text(a));
        assertTrue(text(a).contains("too few defenders to seal all 6 targets (the cheapest cut needs more than 2 cells):"
                + " a cut of 2 cells seals 4 of them"), text(a));
        assertTrue(text(a).contains("2 stay open"), text(a));
    }

    @Test
    void withOneMoreDefenderAllThreeDoorsAreHeld() {
        String[] rows = ROOMS3.clone();
        rows[5] = "@.....d.....@";
        Drawing s = Drawing.of(rows);
        Allocation a = allocate(s, 0);
        assertArrayEquals(sorted(s.cell(2, 3), s.cell(6, 3), s.cell(10, 3)), sorted(a.goals()), text(a));
        assertTrue(text(a).contains("sealing all 6 targets the attackers can reach takes a cut of 3 cells"), text(a));
    }

    @Test
    void matchingMinimisesTheLatestArrival() {
        // Defender 0 is next to the lower door, defender 1 far from both. Greedy in index order would
        // send defender 0 to the nearer door (8,2)... but then defender 1 needs long to the lower one.
        Drawing s = Drawing.of(
                "@@@@@@@@@@@@@@@@@@",
                "@a......@........@",
                "@a...............@",
                "@a......@...t....@",
                "@a......@.....t..@",
                "@a.......d.......@",
                "@a......@.......d@",
                "@@@@@@@@@@@@@@@@@@");
        Allocation a = allocate(s, 0);
        // door (8,2): defender 0 at (9,5) needs 4, defender 1 at (16,6) needs 12; door (8,5): 1 and 9.
        // Either matching has a latest arrival: {0->(8,2), 1->(8,5)} = max(4, 9) = 9, the other max(12, 1) = 12.
        assertEquals(s.cell(8, 2), a.goal(0), text(a));
        assertEquals(s.cell(8, 5), a.goal(1), text(a));
    }

    @Test
    void whenNoMatchingMansEveryCellInTimeTheCutIsStillMannedAsEarlyAsPossible() {
        // Both doors are holdable thanks to defender 0 (2 and 3 moves against the attackers' 5), but
        // defender 1 reaches neither in time (5 and 8); the plan says so and minimises the latest arrival.
        Drawing s = Drawing.of(
                "@@@@@@@@@@@@@@@",
                "@...a....@....@",
                "@...a.........@",
                "@...a....@d.t.@",
                "@...a....@.t..@",
                "@...a.........@",
                "@...a....@..td@",
                "@@@@@@@@@@@@@@@");
        Allocation a = allocate(s, 0);
        assertEquals(s.cell(9, 2), a.goal(0), text(a));
        assertEquals(s.cell(9, 5), a.goal(1), text(a));
        assertTrue(text(a).contains("the defenders cannot man every cut cell in time"), text(a));
    }

    @Test
    void emptyTeamsAndNoTargetsAreHandled() {
        Drawing noAttackers = Drawing.of("d..t", "....");
        Allocation a = allocate(noAttackers, 0);
        assertEquals(1, a.goals().length);
        assertTrue(text(a).contains("1 target no attacker can reach"), text(a));
        Drawing noDefenders = Drawing.of("a..t", "....");
        assertEquals(0, allocate(noDefenders, 0).goals().length);
        assertTrue(text(allocate(noDefenders, 0)).contains("no defenders"));
        Drawing noTargets = Drawing.of("a..d", "....");
        assertArrayEquals(new int[] {noTargets.cell(3, 0)}, allocate(noTargets, 0).goals());
    }

    static GridMap twoRooms() {
        return GridMap.fromRows("two rooms",
                "@@@@@@@@@@@@@@@@@@@@@@@@@@",
                "@............@...........@",
                "@............@...........@",
                "@............@...........@",
                "@............@...........@",
                "@........................@",
                "@........................@",
                "@............@...........@",
                "@............@...........@",
                "@............@...........@",
                "@............@...........@",
                "@@@@@@@@@@@@@@@@@@@@@@@@@@");
    }

    static Instance twoRoomsInstance(int attackers, int defenders, int steps, long seed) {
        GridMap map = twoRooms();
        return InstanceGenerator.generate(map, new Placement(new Rect(1, 1, 5, 10), new Rect(9, 1, 12, 10),
                new Rect(14, 1, 24, 10)), attackers, defenders, steps, seed);
    }

    @Test
    void onTwoRoomsTheDoorIsSealedAndNoAttackerArrives() {
        for (long seed = 1; seed <= 3; seed++) {
            Instance inst = twoRoomsInstance(30, 6, 60, seed);
            RunResult r = new Simulation(inst, Strategies.create("min-cut", Params.empty()), seed).recording(true).run();
            assertEquals(List.of(), RunValidator.check(inst, r.trajectory()), "seed " + seed);
            GridMap map = inst.map();
            int[] door = {map.cell(13, 5), map.cell(13, 6)};
            assertEquals(1, r.allocation().groups().size());
            assertArrayEquals(door, r.allocation().groups().get(0));
            int[] goals = r.allocation().goals();
            assertTrue(Arrays.stream(goals).filter(g -> g == door[0] || g == door[1]).count() == 2);
            assertEquals(0, r.arrived(), "seed " + seed + ": " + String.join("\n", r.allocation().explanation()));
            // the door is held at the end
            int[] last = r.finalCells();
            long onDoor = Arrays.stream(last, inst.attackers(), last.length).filter(c -> c == door[0] || c == door[1]).count();
            assertEquals(2, onDoor);
        }
    }

    @Test
    void withoutDefendersTheSameInstancesAreNotSealed() {
        // The control for the test above: the attackers have the time to arrive.
        for (long seed = 1; seed <= 3; seed++) {
            Instance inst = twoRoomsInstance(30, 6, 60, seed);
            Instance open = new Instance(inst.map(), inst.attackerStarts(), inst.attackerTargets(), new int[0], inst.steps());
            assertTrue(new Simulation(open, Strategies.create("min-cut", Params.empty()), seed).run().arrived() >= 20);
        }
    }

    @Test
    void rerunsAreByteIdentical() {
        Instance inst = twoRoomsInstance(30, 6, 40, 4);
        String a = PlanFile.format(new Simulation(inst, Strategies.create("min-cut", Params.empty()), 4).recording(true).run());
        String b = PlanFile.format(new Simulation(inst, Strategies.create("min-cut", Params.empty()), 4).recording(true).run());
        assertEquals(a, b);
    }

    @Test
    void registeredWithItsParameter() {
        assertTrue(Strategies.names().contains("min-cut"));
        assertEquals(List.of(StrategySettings.MinCut.RACE_MARGIN), Strategies.entries().get("min-cut").parameters());
        assertEquals("min-cut", Strategies.create("min-cut", Params.empty()).name());
        InputException e = assertThrows(InputException.class,
                () -> Strategies.create("min-cut", Params.empty().with("min-cut.raceMargin", "soon")));
        assertEquals("parameter min-cut.raceMargin=soon: not an integer", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("min-cut", Params.empty().with("min-cut.race-margin", "2")));
        assertEquals("parameter min-cut.race-margin is now called min-cut.raceMargin (one key style: owner.camelCase)", e.getMessage());
    }

    @Test
    void runSelectsItByName() throws Exception {
        java.nio.file.Path dir = java.nio.file.Files.createTempDirectory("mincut");
        try {
            GridMap map = twoRooms();
            StringBuilder sb = new StringBuilder("type octile\nheight " + map.height() + "\nwidth " + map.width() + "\nmap\n");
            for (int y = 0; y < map.height(); y++) {
                for (int x = 0; x < map.width(); x++) {
                    sb.append(map.isPassable(x, y) ? '.' : '@');
                }
                sb.append('\n');
            }
            java.nio.file.Path file = dir.resolve("rooms.map");
            java.nio.file.Files.writeString(file, sb.toString());
            for (String strategy : List.of("min-cut", "multi-stage")) {
                Cli.Outcome run = Cli.run("run", "--map", file.toString(), "--attackers", "20", "--defenders", "4",
                        "--attacker-area", "1,1,5,10", "--defender-area", "9,1,12,10", "--target-area", "14,1,24,10",
                        "--steps", "50", "--strategy", strategy, "--param", strategy + ".raceMargin=1");
                String o = run.out();
                assertEquals(0, run.code(), run.err());
                assertTrue(o.contains("strategy " + strategy), o);
                assertTrue(o.strip().endsWith("result arrived=0 attackers=20 defenders=4 steps=50"), o);
            }
            Cli.Outcome bad = Cli.run("run", "--map", file.toString(), "--strategy", "min-cut", "--param", "min-cut.margin=1");
            assertEquals(2, bad.code());
            assertTrue(bad.err().contains("unknown parameter min-cut.margin"), bad.err());
        } finally {
            try (var files = java.nio.file.Files.walk(dir)) {
                for (java.nio.file.Path p : files.sorted(java.util.Comparator.reverseOrder()).collect(Collectors.toList())) {
                    java.nio.file.Files.delete(p);
                }
            }
        }
    }
}
