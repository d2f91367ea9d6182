package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

class LazyDistancesTest {
    private static final int UNREACHABLE = DistanceFields.UNREACHABLE;
    private static final long UNBOUNDED = Long.MAX_VALUE;

    /** A maze with dead ends and a sealed room (bottom right, x 12..14, y 9..10). */
    private static final GridMap MAZE = GridMap.fromRows("maze",
            "...@.......@.@.",
            ".@.@.@@@@@.@@@.",
            ".@...@...@.....",
            ".@@@@@.@.@@@@@.",
            ".....@.@.......",
            "@@@@.@.@@@@@@@.",
            "...@...@.....@.",
            ".@.@@@@@.@@@.@.",
            ".@.......@.@@@@",
            ".@@@@@@@@@.@...",
            "...........@...");

    private static GridMap randomMap(int w, int h, double blocked, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        boolean[] p = new boolean[w * h];
        for (int i = 0; i < p.length; i++) {
            p[i] = rng.nextDouble() >= blocked;
        }
        // a walled pocket in the middle, so some passable cells are unreachable from most goals
        int cx = w / 2;
        int cy = h / 2;
        for (int y = cy - 3; y <= cy + 3; y++) {
            for (int x = cx - 3; x <= cx + 3; x++) {
                boolean wall = y == cy - 3 || y == cy + 3 || x == cx - 3 || x == cx + 3;
                p[y * w + x] = !wall;
            }
        }
        return new GridMap("random-" + seed, w, h, p);
    }

    private static int[] shuffled(int n, SplittableRandom rng) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
        return a;
    }

    /** Cells ordered adversarially: unreachable and blocked first, then farthest first, the goal last. */
    private static int[] farFirst(int[] field) {
        Integer[] order = new Integer[field.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (a, b) -> field[a] != field[b] ? Integer.compare(field[b], field[a]) : Integer.compare(a, b));
        return Arrays.stream(order).mapToInt(Integer::intValue).toArray();
    }

    private static void assertAllExact(GridMap map, LazyDistances lazy, int goal, int slot, int[] order) {
        int[] field = map.distances().to(goal);
        for (int c : order) {
            assertEquals(field[c], lazy.distance(slot, c), () -> "goal " + map.format(goal) + " cell " + map.format(c));
        }
    }

    private static void checkMapAllOrders(GridMap map, long seed, int goals) {
        SplittableRandom rng = new SplittableRandom(seed);
        int unreachableSeen = 0;
        for (int k = 0; k < goals; k++) {
            int goal = rng.nextInt(map.cells());
            int ref = rng.nextInt(map.cells());
            int[] field = map.distances().to(goal);
            for (int d : field) {
                if (d == UNREACHABLE) {
                    unreachableSeen++;
                }
            }
            // random order
            LazyDistances a = new LazyDistances(map, UNBOUNDED);
            assertAllExact(map, a, goal, a.slot(goal, ref), shuffled(map.cells(), rng));
            // far and unreachable cells first, the goal last
            LazyDistances b = new LazyDistances(map, UNBOUNDED);
            assertAllExact(map, b, goal, b.slot(goal, ref), farFirst(field));
            // the goal first, then the reference, then everything in reverse index order
            LazyDistances c = new LazyDistances(map, UNBOUNDED);
            int s = c.slot(goal, ref);
            assertEquals(map.isPassable(goal) ? 0 : UNREACHABLE, c.distance(s, goal));
            assertEquals(field[ref], c.distance(s, ref));
            int[] rev = new int[map.cells()];
            for (int i = 0; i < rev.length; i++) {
                rev[i] = rev.length - 1 - i;
            }
            assertAllExact(map, c, goal, s, rev);
        }
        assertTrue(unreachableSeen > 0, "the maps must have unreachable cells to test them");
    }

    @Test
    void equalsBfsOnRandomMapsInEveryOrder() {
        for (long seed = 1; seed <= 5; seed++) {
            checkMapAllOrders(randomMap(40, 30, 0.25, seed), seed * 31, 12);
        }
        // wide enough (79 blocks) that block tables start narrow and widen both ways
        checkMapAllOrders(randomMap(200, 100, 0.25, 8), 77, 6);
    }

    @Test
    void equalsBfsOnADrawnMaze() {
        checkMapAllOrders(MAZE, 7, 40);
        // named cells: the sealed room, a wall, the goal itself, the far corner
        LazyDistances lazy = new LazyDistances(MAZE, UNBOUNDED);
        int room = MAZE.cell(12, 10); // inside the sealed bottom-right room
        int s = lazy.slot(MAZE.cell(0, 0), MAZE.cell(14, 10));
        assertEquals(UNREACHABLE, lazy.distance(s, room));
        assertEquals(UNREACHABLE, lazy.distance(s, MAZE.cell(3, 0))); // blocked
        assertEquals(0, lazy.distance(s, MAZE.cell(0, 0)));
        assertEquals(MAZE.distances().between(MAZE.cell(14, 0), MAZE.cell(0, 0)), lazy.distance(s, MAZE.cell(14, 0)));
        int inside = lazy.slot(room, 0);
        assertEquals(UNREACHABLE, lazy.distance(inside, MAZE.cell(0, 0)));
        assertEquals(1, lazy.distance(inside, MAZE.cell(13, 10)));
    }

    @Test
    void manyGoalsInterleavedShareOneInstance() {
        GridMap map = randomMap(40, 30, 0.25, 11);
        SplittableRandom rng = new SplittableRandom(5);
        LazyDistances lazy = new LazyDistances(map, UNBOUNDED);
        int[] goals = new int[60];
        int[] slots = new int[goals.length];
        for (int k = 0; k < goals.length; k++) {
            goals[k] = rng.nextInt(map.cells());
            slots[k] = lazy.slot(goals[k], rng.nextInt(map.cells()));
        }
        for (int q = 0; q < 50_000; q++) {
            int k = rng.nextInt(goals.length);
            int c = rng.nextInt(map.cells());
            assertEquals(map.distances().between(c, goals[k]), lazy.distance(slots[k], c));
        }
    }

    @Test
    void manyGoalsEachAskedForItselfFirst() {
        // one block per new goal, so the shared pool grows while a goal's search is being created
        GridMap map = randomMap(40, 30, 0.25, 6);
        LazyDistances lazy = new LazyDistances(map, UNBOUNDED);
        int[] slots = new int[map.cells()];
        for (int g = 0; g < map.cells(); g++) {
            slots[g] = lazy.slot(g, map.cells() - 1 - g);
            assertEquals(map.isPassable(g) ? 0 : UNREACHABLE, lazy.distance(slots[g], g));
        }
        SplittableRandom rng = new SplittableRandom(2);
        for (int q = 0; q < 100_000; q++) {
            int g = rng.nextInt(map.cells());
            int c = rng.nextInt(map.cells());
            assertEquals(map.distances().between(c, g), lazy.distance(slots[g], c));
        }
        assertEquals(lazy.recountStored(), lazy.storedCells());
    }

    @Test
    void closedCellsAreAnsweredWithoutSearching() {
        GridMap map = randomMap(40, 30, 0.25, 3);
        LazyDistances lazy = new LazyDistances(map, UNBOUNDED);
        int goal = firstPassable(map, map.cell(1, 1));
        int s = lazy.slot(goal, map.cell(38, 28));
        int far = firstPassable(map, map.cell(30, 25));
        assertEquals(map.distances().between(far, goal), lazy.distance(s, far));
        long after = lazy.expansions();
        assertTrue(after > 0);
        assertEquals(map.distances().between(far, goal), lazy.distance(s, far));
        assertEquals(0, lazy.distance(s, goal));
        assertEquals(after, lazy.expansions(), "closed cells need no expansion");
        // blocked and other-component cells need no search either
        LazyDistances fresh = new LazyDistances(map, UNBOUNDED);
        int t = fresh.slot(goal, 0);
        int blocked = map.cell(17, 12); // the pocket's wall
        assertEquals(UNREACHABLE, fresh.distance(t, blocked));
        assertEquals(UNREACHABLE, fresh.distance(t, map.cell(20, 15))); // inside the pocket
        assertEquals(0, fresh.expansions());
        assertEquals(0, fresh.storedCells());
    }

    @Test
    void staysExactAndWithinBudgetWhileEvicting() {
        GridMap map = randomMap(40, 30, 0.25, 4);
        int table = (map.cells() + LazyDistances.BLOCK - 1) / LazyDistances.BLOCK;
        long budget = 2L * (map.cells() + LazyDistances.BLOCK + 1 + table + 64 * 3 * 2); // about two whole searches, not 25
        SplittableRandom rng = new SplittableRandom(9);
        LazyDistances lazy = new LazyDistances(map, budget);
        LazyDistances unbounded = new LazyDistances(map, UNBOUNDED);
        int[] goals = new int[25];
        int[] slots = new int[goals.length];
        int[] free = new int[goals.length];
        for (int k = 0; k < goals.length; k++) {
            goals[k] = rng.nextInt(map.cells());
            int ref = rng.nextInt(map.cells());
            slots[k] = lazy.slot(goals[k], ref);
            free[k] = unbounded.slot(goals[k], ref);
        }
        int mostHeld = 0;
        for (int q = 0; q < 30_000; q++) {
            int k = rng.nextInt(goals.length);
            int c = rng.nextInt(map.cells());
            int want = map.distances().between(c, goals[k]);
            assertEquals(want, lazy.distance(slots[k], c));
            assertEquals(want, unbounded.distance(free[k], c));
            assertTrue(lazy.storedCells() <= budget || lazy.residentGoals() == 1,
                    () -> lazy.storedCells() + " > " + budget + " with " + lazy.residentGoals() + " goals held");
            assertEquals(lazy.recountStored(), lazy.storedCells());
            mostHeld = Math.max(mostHeld, lazy.residentGoals());
        }
        assertTrue(mostHeld >= 2, "the budget holds several small searches at once: " + mostHeld);
        assertTrue(lazy.expansions() > 2 * unbounded.expansions(), "goals were evicted and rebuilt");
        assertEquals(unbounded.recountStored(), unbounded.storedCells());
        assertTrue(unbounded.storedCells() > 4 * budget, "the unbounded run holds much more");
    }

    @Test
    void aSingleGoalMayExceedTheBudgetUntilAnotherNeedsRoom() {
        GridMap map = randomMap(40, 30, 0.25, 2);
        LazyDistances lazy = new LazyDistances(map, LazyDistances.BLOCK);
        int a = firstPassable(map, map.cell(0, 0));
        int b = firstPassable(map, map.cell(39, 29));
        int sa = lazy.slot(a, b);
        int sb = lazy.slot(b, a);
        assertAllExact(map, lazy, a, sa, farFirst(map.distances().to(a)));
        assertTrue(lazy.storedCells() > LazyDistances.BLOCK, "one whole search exceeds one block");
        assertEquals(1, lazy.residentGoals());
        assertEquals(lazy.recountStored(), lazy.storedCells());
        assertEquals(map.distances().between(a, b), lazy.distance(sb, a));
        assertEquals(1, lazy.residentGoals(), "the other goal was evicted");
        assertEquals(map.distances().between(b, a), lazy.distance(sa, b), "rebuilt, same value");
        assertEquals(1, lazy.residentGoals());
    }

    @Test
    void evictsTheLeastRecentlyUsedGoal() {
        GridMap open = GridMap.fromRows("open", "..........", "..........", "..........");
        // each goal: table (base + 1 block) + heap 64 * 3 + one block; the budget holds two, not three
        long perGoal = 2 + 64 * 3 + LazyDistances.BLOCK;
        LazyDistances lazy = new LazyDistances(open, 2 * perGoal + 100);
        int a = lazy.slot(0, 29);
        int b = lazy.slot(9, 20);
        int c = lazy.slot(20, 9);
        assertEquals(11, lazy.distance(a, 29));
        assertEquals(11, lazy.distance(b, 20));
        assertEquals(perGoal * 2, lazy.storedCells());
        assertEquals(11, lazy.distance(a, 29)); // a is now the most recently used
        assertEquals(11, lazy.distance(c, 9));
        assertTrue(lazy.isResident(a));
        assertTrue(!lazy.isResident(b), "b was least recently used");
        assertTrue(lazy.isResident(c));
        assertEquals(11, lazy.distance(b, 20)); // rebuilt: evicts a, used before c
        assertTrue(!lazy.isResident(a));
        assertEquals(lazy.recountStored(), lazy.storedCells());
    }

    @Test
    void sameGoalSameSlotAndReferenceKeptFromFirstCall() {
        GridMap map = randomMap(40, 30, 0.25, 1);
        LazyDistances lazy = new LazyDistances(map, UNBOUNDED);
        assertEquals(0, lazy.slot(5, 100));
        assertEquals(1, lazy.slot(700, 100));
        assertEquals(0, lazy.slot(5, 900));
        assertEquals(1, lazy.slot(700, 5));
        assertEquals(2, lazy.slot(100, 5));
        assertAllExact(map, lazy, 5, 0, shuffled(map.cells(), new SplittableRandom(1)));
    }

    @Test
    void rejectsBadArguments() {
        GridMap map = randomMap(40, 30, 0.25, 1);
        assertThrows(NullPointerException.class, () -> new LazyDistances(null, 1000));
        assertThrows(IllegalArgumentException.class, () -> new LazyDistances(map, LazyDistances.BLOCK - 1));
        LazyDistances lazy = new LazyDistances(map, LazyDistances.BLOCK);
        assertThrows(IllegalArgumentException.class, () -> lazy.slot(-1, 0));
        assertThrows(IllegalArgumentException.class, () -> lazy.slot(map.cells(), 0));
        assertThrows(IllegalArgumentException.class, () -> lazy.slot(0, -1));
        assertThrows(IllegalArgumentException.class, () -> lazy.slot(0, map.cells()));
        assertThrows(IllegalArgumentException.class, () -> lazy.distance(0, 0)); // no slot yet
        int s = lazy.slot(0, 0);
        assertThrows(IllegalArgumentException.class, () -> lazy.distance(s + 1, 0));
        assertThrows(IllegalArgumentException.class, () -> lazy.distance(-1, 0));
        assertThrows(IllegalArgumentException.class, () -> lazy.distance(s, -1));
        assertThrows(IllegalArgumentException.class, () -> lazy.distance(s, map.cells()));
    }

    @Test
    void aNearbyQueryOnALargeMapSearchesLittle() {
        GridMap big = randomMap(1024, 1024, 0.10, 42);
        int goal = firstPassable(big, big.cell(300, 500));
        int cell = firstPassable(big, big.cell(600, 500));
        LazyDistances lazy = new LazyDistances(big, UNBOUNDED);
        int s = lazy.slot(goal, cell);
        int d = lazy.distance(s, cell);
        assertEquals(big.distances().between(cell, goal), d);
        assertTrue(d >= 300 && d < 400, "about 300 away: " + d);
        assertTrue(lazy.expansions() < big.cells() / 10, "expanded " + lazy.expansions());
        assertTrue(lazy.storedCells() < big.cells() / 4, "stored " + lazy.storedCells());
    }

    private static int firstPassable(GridMap map, int from) {
        for (int c = from; c < map.cells(); c++) {
            if (map.isPassable(c)) {
                return c;
            }
        }
        throw new AssertionError("no passable cell after " + from);
    }
}
