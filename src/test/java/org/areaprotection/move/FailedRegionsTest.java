package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.areaprotection.grid.Components;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** A failed search's side answers other searches between its inside and outside while its wall holds, and only then. */
class FailedRegionsTest {
    private final GridMap map;
    private final int[] occupant;
    private final MoverCells scratch;
    private final AStar astar;
    private final Components.Closed byOccupant;

    FailedRegionsTest() {
        boolean[] passable = new boolean[20 * 10];
        Arrays.fill(passable, true);
        map = new GridMap("open", 20, 10, passable);
        scratch = new MoverCells(map);
        occupant = scratch.occupant;
        astar = scratch.astar;
        for (int y = 0; y < 10; y++) {
            occupant[map.cell(10, y)] = y; // a wall of opponents, ids 0..9, across the map at x = 10
        }
        byOccupant = c -> occupant[c] >= 0;
    }

    private int search(int from, int to) {
        return astar.search(new SearchRequest().between(from, to).field(map.distances().field(to), false).blocking(occupant, 0, 10),
                new int[200]);
    }

    /** Records the last failed search's region with its certificate, as the mover does. */
    private void record(FailedRegions regions, long cost) {
        int[] wall = new int[AStar.MAX_BOUNDARY];
        int w = astar.failureCertificate(wall);
        assertTrue(w >= 0, "the failure has a certificate");
        regions.record(wall, w, astar, cost);
    }

    @Test
    void aRegionAnswersOtherStartsAndGoalsWhileItsWallHolds() {
        assertEquals(-1, search(map.cell(2, 2), map.cell(15, 5)));
        int[] region = new int[AStar.MAX_REGION];
        assertEquals(100, astar.failureRegion(region), "the start's side, all of it expanded");
        FailedRegions regions = new FailedRegions(scratch, map);
        record(regions, 100);

        assertEquals(100, regions.failing(map.cell(5, 7), map.cell(18, 1), byOccupant), "another start inside, another goal outside");
        assertEquals(100, regions.failing(map.cell(18, 1), map.cell(3, 3), byOccupant), "from outside to a goal inside");
        assertEquals(-1, regions.failing(map.cell(3, 3), map.cell(4, 4), byOccupant), "both inside: a way may exist");
        assertEquals(-1, regions.failing(map.cell(12, 3), map.cell(18, 4), byOccupant), "both outside");
        assertEquals(-1, regions.failing(map.cell(5, 7), map.cell(18, 1), c -> false), "the wall does not block this agent");

        occupant[map.cell(10, 9)] = -1; // the wall opens at its end
        assertEquals(-1, regions.failing(map.cell(5, 7), map.cell(18, 1), byOccupant));
        assertTrue(search(map.cell(5, 7), map.cell(18, 1)) > 0, "and a search finds the way");
        occupant[map.cell(10, 9)] = 9;

        regions.release();
        assertEquals(-1, regions.failing(map.cell(5, 7), map.cell(18, 1), byOccupant), "released: nothing kept");
        assertEquals(0, Arrays.stream(scratch.regionBits(map.cells())).filter(b -> b != 0).count(), "the pooled bits are idle again");
    }

    @Test
    void aGoalsPocketFoundByTheSealCheckIsARegionToo() {
        // the goal at (15, 5) walled in by opponents 20..23 on its four sides: the look from the goal finds the pocket
        int goal = map.cell(15, 5);
        int id = 20;
        for (int c : new int[] {goal - 20, goal - 1, goal + 1, goal + 20}) {
            occupant[c] = id++;
        }
        int len = astar.search(new SearchRequest().between(map.cell(12, 5), goal).field(map.distances().field(goal), false)
                .blocking(occupant, 0, 24), new int[200]);
        assertEquals(-1, len);
        int[] region = new int[AStar.MAX_REGION];
        assertEquals(1, astar.failureRegion(region));
        assertEquals(goal, region[0]);
        FailedRegions regions = new FailedRegions(scratch, map);
        record(regions, 1);
        assertTrue(regions.failing(map.cell(2, 2), goal, c -> occupant[c] >= 0) >= 0, "any start outside fails towards it");
        regions.release();
    }

    /** A local repair's search from {@code from}, with {@code marked} blocked too (its team-mate, not an opponent). */
    private int repairSearch(int from, int to, int marked) {
        int[] marks = new int[map.cells()];
        marks[marked] = 1;
        return astar.search(new SearchRequest().between(from, to).field(map.distances().field(to), false).blocking(occupant, 0, 10)
                .alsoMarked(marks, 1), new int[200]);
    }

    @Test
    void aMarkedTeamMateTheSideEnclosesJoinsItSoThePlainSearchIsAnsweredToo() {
        int start = map.cell(3, 3);
        int goal = map.cell(15, 5);
        assertEquals(-1, repairSearch(start, goal, map.cell(4, 3)));
        int[] wall = new int[AStar.MAX_BOUNDARY];
        int w = astar.failureCertificate(wall);
        assertEquals(10, w, "the opponents at x = 10, each once, without the team-mate");
        for (int i = 0; i < w; i++) {
            assertEquals(10, wall[i] % 20);
        }
        int[] region = new int[AStar.MAX_REGION];
        int r = astar.failureRegion(region);
        assertEquals(100, r, "99 cells expanded and the team-mate's");
        assertTrue(Arrays.stream(region, 0, r).anyMatch(c -> c == map.cell(4, 3)));
        FailedRegions regions = new FailedRegions(scratch, map);
        regions.record(wall, w, astar, 99);
        assertEquals(99, regions.failing(start, goal, byOccupant), "the plain search, the team-mate not blocking it");
        assertEquals(99, regions.failing(map.cell(4, 3), goal, byOccupant), "and the team-mate's own");
        assertEquals(-1, search(start, goal), "as a search says");
        regions.release();
    }

    @Test
    void aMarkedTeamMateInTheDoorStaysInTheWall() {
        occupant[map.cell(10, 9)] = -1; // the door, where the team-mate stands
        int start = map.cell(9, 8);
        int goal = map.cell(15, 5);
        assertEquals(-1, repairSearch(start, goal, map.cell(10, 9)));
        int[] wall = new int[AStar.MAX_BOUNDARY];
        int w = astar.failureCertificate(wall);
        assertEquals(10, w, "nine opponents and the team-mate");
        assertTrue(Arrays.stream(wall, 0, w).anyMatch(c -> c == map.cell(10, 9)));
        FailedRegions regions = new FailedRegions(scratch, map);
        regions.record(wall, w, astar, 100);
        assertEquals(-1, regions.failing(start, goal, byOccupant), "the door is open to the plain search");
        assertTrue(search(start, goal) > 0, "which finds the way");
        regions.release();
        occupant[map.cell(10, 9)] = 9;
    }

    @Test
    void anOpenedWallCellWithTheCrowdBehindItStillClosesTheSide() {
        for (int y = 0; y < 10; y++) {
            occupant[map.cell(11, y)] = 20 + y; // a second row of opponents behind the wall
        }
        Components.Closed opponents = c -> occupant[c] >= 0;
        int start = map.cell(3, 3);
        int goal = map.cell(15, 5);
        assertEquals(-1, search(start, goal));
        int[] wall = new int[AStar.MAX_BOUNDARY];
        int w = astar.failureCertificate(wall);
        FailedRegions regions = new FailedRegions(scratch, map);
        long ticket = regions.record(wall, w, astar, 100);
        assertTrue(ticket >= 0);

        occupant[map.cell(10, 4)] = -1; // the wall opens, the row behind holds
        assertEquals(-1, regions.failing(start, goal, opponents), "the wall itself no longer holds");
        assertTrue(regions.closedAgain(ticket, start, goal, opponents), "but the opened cell leads nowhere");
        assertTrue(regions.closedAgain(ticket, goal, start, opponents), "from outside in as well");
        assertEquals(-1, astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 0, 30), new int[200]), "as a search says");

        occupant[map.cell(11, 4)] = -1; // the row behind opens too: a way through
        assertFalse(regions.closedAgain(ticket, start, goal, opponents));
        assertTrue(astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 0, 30), new int[200]) > 0);
        occupant[map.cell(12, 4)] = 40; // a third opponent: the two opened cells are a pocket
        assertTrue(regions.closedAgain(ticket, start, goal, opponents));
        assertEquals(-1, astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 0, 41), new int[200]));
        occupant[map.cell(12, 4)] = -1;
        occupant[map.cell(11, 4)] = 24;
        assertFalse(regions.closedAgain(ticket, start, goal, c -> false), "nothing blocks this agent: the way is open");
        assertFalse(regions.closedAgain(ticket, start, map.cell(4, 4), opponents), "both inside: not this region's question");
        assertEquals(0, Arrays.stream(scratch.regionBits(map.cells())).filter(b -> (b & ~((1 << FailedRegions.SLOTS) - 1)) != 0).count(),
                "no visit marks left behind");

        for (int i = 0; i < FailedRegions.SLOTS; i++) {
            occupant[map.cell(10, 4)] = 4;
            assertEquals(-1, search(map.cell(3, 3 + i % 2), goal));
            regions.record(wall, astar.failureCertificate(wall), astar, 1);
        }
        occupant[map.cell(10, 4)] = -1;
        assertFalse(regions.closedAgain(ticket, start, goal, opponents), "the region has been replaced");
        regions.release();
    }

    @Test
    void anOpenedWallCellFarFromTheCrowdBehindIsLeftToTheSearch() {
        int start = map.cell(3, 3);
        int goal = map.cell(15, 5);
        assertEquals(-1, search(start, goal));
        int[] wall = new int[AStar.MAX_BOUNDARY];
        FailedRegions regions = new FailedRegions(scratch, map);
        long ticket = regions.record(wall, astar.failureCertificate(wall), astar, 100);
        occupant[map.cell(10, 4)] = -1;
        // the far side is open: the look runs out of its budget (or meets the goal) and does not claim a failure
        assertFalse(regions.closedAgain(ticket, start, goal, c -> occupant[c] >= 0));
        occupant[map.cell(10, 4)] = 4;
        regions.release();
    }
}
