package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** A* against plain BFS on the grid with agents blocked, and the fast failure for sealed goals. */
class AStarTest {

    /** BFS distance from start to goal where {@code blocked} cells (never the start) cannot be entered. */
    private static int bfs(GridMap map, int start, int goal, boolean[] blocked) {
        int[] dist = new int[map.cells()];
        Arrays.fill(dist, -1);
        int[] queue = new int[map.cells()];
        int head = 0;
        int tail = 0;
        dist[start] = 0;
        queue[tail++] = start;
        int[] nb = new int[4];
        while (head < tail) {
            int c = queue[head++];
            if (c == goal) {
                return dist[c];
            }
            int k = map.neighbours(c, nb);
            for (int i = 0; i < k; i++) {
                int v = nb[i];
                if (dist[v] < 0 && !blocked[v]) {
                    dist[v] = dist[c] + 1;
                    queue[tail++] = v;
                }
            }
        }
        return -1;
    }

    @Test
    void lengthsEqualBreadthFirstSearchAroundBlockingAgents() {
        SplittableRandom rng = new SplittableRandom(5);
        int compared = 0;
        int failures = 0;
        for (int m = 0; m < 60; m++) {
            int w = 10 + rng.nextInt(40);
            int h = 10 + rng.nextInt(40);
            boolean[] passable = new boolean[w * h];
            for (int i = 0; i < passable.length; i++) {
                passable[i] = rng.nextDouble() > 0.2;
            }
            GridMap map = new GridMap("r" + m, w, h, passable);
            AStar astar = new AStar(map);
            LazyDistances lazy = new LazyDistances(map, 4096); // small: evictions happen, values stay exact
            int[] occupant = new int[map.cells()];
            Arrays.fill(occupant, -1);
            boolean[] blocked = new boolean[map.cells()];
            double crowd = 0.1 + 0.4 * rng.nextDouble();
            for (int c = 0; c < map.cells(); c++) {
                if (!passable[c]) {
                    blocked[c] = true;
                } else if (rng.nextDouble() < crowd) {
                    occupant[c] = 100 + rng.nextInt(50); // opponents: ids 100..149
                    blocked[c] = true;
                }
            }
            int[] out = new int[w * h];
            for (int q = 0; q < 30; q++) {
                int start = rng.nextInt(map.cells());
                int goal = rng.nextInt(map.cells());
                if (!passable[start] || !passable[goal] || start == goal) {
                    continue;
                }
                boolean startWasBlocked = blocked[start];
                blocked[start] = false;
                org.areaprotection.grid.DistanceField field = map.distances().field(goal);
                int len = astar.search(new SearchRequest().between(start, goal).field(field, false).blocking(occupant, 100, 150), out);
                int[] path = Arrays.copyOf(out, Math.max(len, 0));
                int viaLazy = astar.search(new SearchRequest().between(start, goal).lazy(lazy, lazy.slot(goal, start)).blocking(occupant, 100, 150), out);
                int expected = bfs(map, start, goal, blocked);
                blocked[start] = startWasBlocked;
                assertEquals(expected, len, "map " + m + " from " + map.format(start) + " to " + map.format(goal));
                assertEquals(len, viaLazy, "lazy distances, map " + m);
                assertArrayEquals(path, Arrays.copyOf(out, Math.max(len, 0)), "lazy distances give the same path, map " + m);
                compared++;
                if (expected < 0) {
                    failures++;
                }
            }
        }
        assertTrue(compared > 1000, "compared " + compared);
        assertTrue(failures > 100, "failures " + failures); // the sealed-goal check is exercised
    }

    private static final GridMap OPEN = openMap(200);

    private static GridMap openMap(int side) {
        boolean[] passable = new boolean[side * side];
        Arrays.fill(passable, true);
        return new GridMap("open", side, side, passable);
    }

    private static int[] noOccupants(GridMap map) {
        int[] occupant = new int[map.cells()];
        Arrays.fill(occupant, -1);
        return occupant;
    }

    @Test
    void aGoalSealedInByOpponentsFailsWithoutExploringTheMap() {
        GridMap map = OPEN;
        int[] occupant = noOccupants(map);
        int goal = map.cell(100, 100);
        // a ring of opponents (ids 5..) at Chebyshev distance 3 around the goal
        int id = 5;
        for (int y = 97; y <= 103; y++) {
            for (int x = 97; x <= 103; x++) {
                if (Math.max(Math.abs(x - 100), Math.abs(y - 100)) == 3) {
                    occupant[map.cell(x, y)] = id++;
                }
            }
        }
        AStar astar = new AStar(map);
        int start = map.cell(3, 5);
        int len = astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 5, id), new int[400]);
        assertEquals(-1, len);
        // 4 x the estimate + 64 expansions before the check, then the 25-cell pocket: far below the map's 40,000
        assertTrue(astar.expanded() < 2_000, "expanded " + astar.expanded());
    }

    /**
     * A pocket larger than the first checks' limits: the look from the goal resumes at each check instead of
     * starting over, so the third check finds the pocket closed, and the certificate is its wall of
     * opponents, each cell once.
     */
    @Test
    void aLargerPocketIsFoundByResumedChecksWithItsWallAsCertificate() {
        GridMap map = OPEN;
        int[] occupant = noOccupants(map);
        int goal = map.cell(100, 100);
        java.util.Set<Integer> ring = new java.util.TreeSet<>();
        int id = 5;
        for (int y = 91; y <= 109; y++) {
            for (int x = 91; x <= 109; x++) {
                if (Math.max(Math.abs(x - 100), Math.abs(y - 100)) == 9) {
                    occupant[map.cell(x, y)] = id++;
                    if (Math.abs(x - 100) != Math.abs(y - 100)) {
                        ring.add(map.cell(x, y)); // the corners touch no pocket cell by a side
                    }
                }
            }
        }
        AStar astar = new AStar(map);
        int start = map.cell(100, 111); // 11 moves away: checks after 108, 216 and 432 expansions; the pocket has 289 cells
        int len = astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 5, id), new int[400]);
        assertEquals(-1, len);
        assertTrue(astar.expanded() <= 432, "expanded " + astar.expanded());
        int[] cert = new int[AStar.MAX_BOUNDARY];
        int k = astar.failureCertificate(cert);
        assertEquals(ring.size(), k, "the ring but its corners, each cell once");
        java.util.Set<Integer> got = new java.util.TreeSet<>();
        for (int i = 0; i < k; i++) {
            got.add(cert[i]);
        }
        assertEquals(ring, got);
        // the same pocket opened on the far side: the search, past its checks, finds the way round and in
        occupant[map.cell(91, 100)] = -1;
        boolean[] blocked = new boolean[map.cells()];
        for (int c = 0; c < map.cells(); c++) {
            blocked[c] = occupant[c] >= 0;
        }
        long before = astar.expanded();
        len = astar.search(new SearchRequest().between(start, goal).field(map.distances().field(goal), false)
                .blocking(occupant, 5, id), new int[400]);
        assertEquals(bfs(map, start, goal, blocked), len);
        assertTrue(astar.expanded() - before > 108, "the checks ran: expanded " + (astar.expanded() - before));
    }
}
