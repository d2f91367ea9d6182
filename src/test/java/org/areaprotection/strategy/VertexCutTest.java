package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** The max-flow cut against brute force on small random maps, and its tie-breaks on drawn ones. */
class VertexCutTest {

    /** Brute force: the cheapest (fewest cells, then fewest passable neighbours) set of free non-source cells sealing the sinks, up to maxSize cells; null if none. */
    private static int[] bruteForce(GridMap map, boolean[] source, int[] sinks, int maxSize) {
        List<Integer> candidates = new ArrayList<>();
        for (int c = 0; c < map.cells(); c++) {
            if (map.isPassable(c) && !source[c]) {
                candidates.add(c);
            }
        }
        int[] cand = candidates.stream().mapToInt(Integer::intValue).toArray();
        for (int size = 0; size <= maxSize; size++) {
            int[] best = null;
            int bestP = Integer.MAX_VALUE;
            int[] idx = new int[size];
            for (int i = 0; i < size; i++) {
                idx[i] = i;
            }
            if (size > cand.length) {
                break;
            }
            while (true) {
                int[] set = new int[size];
                for (int i = 0; i < size; i++) {
                    set[i] = cand[idx[i]];
                }
                if (seals(map, source, sinks, set)) {
                    int p = 0;
                    int[] nb = new int[4];
                    for (int c : set) {
                        p += map.neighbours(c, nb);
                    }
                    if (p < bestP) {
                        bestP = p;
                        best = set;
                    }
                }
                int i = size - 1;
                while (i >= 0 && idx[i] == cand.length - size + i) {
                    i--;
                }
                if (i < 0) {
                    break;
                }
                idx[i]++;
                for (int j = i + 1; j < size; j++) {
                    idx[j] = idx[j - 1] + 1;
                }
            }
            if (best != null) {
                return best;
            }
        }
        return null;
    }

    static boolean seals(GridMap map, boolean[] source, int[] sinks, int[] held) {
        boolean[] blocked = new boolean[map.cells()];
        for (int c : held) {
            blocked[c] = true;
        }
        boolean[] seen = new boolean[map.cells()];
        int[] queue = new int[map.cells()];
        int tail = 0;
        for (int c = 0; c < map.cells(); c++) {
            if (source[c] && map.isPassable(c)) {
                seen[c] = true;
                queue[tail++] = c;
            }
        }
        int[] nb = new int[4];
        for (int head = 0; head < tail; head++) {
            int k = map.neighbours(queue[head], nb);
            for (int i = 0; i < k; i++) {
                if (!seen[nb[i]] && !blocked[nb[i]]) {
                    seen[nb[i]] = true;
                    queue[tail++] = nb[i];
                }
            }
        }
        for (int t : sinks) {
            if (seen[t]) {
                return false;
            }
        }
        return true;
    }

    private static int neighbourSum(GridMap map, int[] set) {
        int p = 0;
        int[] nb = new int[4];
        for (int c : set) {
            p += map.neighbours(c, nb);
        }
        return p;
    }

    private record Case(GridMap map, boolean[] source, int[] sinks) {
    }

    private static Case randomCase(SplittableRandom rng) {
        int w = 4 + rng.nextInt(3);
        int h = 4 + rng.nextInt(2);
        boolean[] pass = new boolean[w * h];
        for (int c = 0; c < pass.length; c++) {
            pass[c] = rng.nextInt(100) >= 25;
        }
        GridMap map = new GridMap("random", w, h, pass);
        int[] free = java.util.stream.IntStream.range(0, w * h).filter(map::isPassable).toArray();
        for (int i = free.length - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = free[i];
            free[i] = free[j];
            free[j] = t;
        }
        int s = Math.min(free.length / 3, 1 + rng.nextInt(3));
        int k = Math.min(free.length - s, 1 + rng.nextInt(4));
        boolean[] source = new boolean[w * h];
        for (int i = 0; i < s; i++) {
            source[free[i]] = true;
        }
        return new Case(map, source, Arrays.copyOfRange(free, s, s + k));
    }

    @Test
    void sealingAllSinksFindsTheCheapestCutOnRandomMaps() {
        SplittableRandom rng = new SplittableRandom(11);
        int checked = 0;
        for (int round = 0; round < 150; round++) {
            Case c = randomCase(rng);
            int budget = 1 + rng.nextInt(4);
            VertexCut vc = new VertexCut(c.map(), c.source(), budget);
            boolean fits = true;
            for (int t : c.sinks()) {
                fits &= vc.tryAddSink(t);
            }
            int[] brute = bruteForce(c.map(), c.source(), c.sinks(), budget);
            assertEquals(brute != null, fits, "round " + round);
            if (fits) {
                assertEquals(brute.length, vc.cutSize(), "round " + round);
                vc.preferNarrowCells();
                int[] cut = vc.cutCells();
                assertEquals(brute.length, cut.length, "round " + round);
                assertEquals(cut.length, vc.cutSize());
                assertEquals(neighbourSum(c.map(), brute), neighbourSum(c.map(), cut), "round " + round);
                assertTrue(seals(c.map(), c.source(), c.sinks(), cut), "round " + round);
                checked++;
            }
        }
        assertTrue(checked > 50, "too few cases had a cut: " + checked);
    }

    @Test
    void addingSinksOneByOneKeepsExactlyTheOnesThatFit() {
        SplittableRandom rng = new SplittableRandom(5);
        int rejected = 0;
        for (int round = 0; round < 120; round++) {
            Case c = randomCase(rng);
            int budget = 1 + rng.nextInt(3);
            VertexCut vc = new VertexCut(c.map(), c.source(), budget);
            boolean narrowFirst = rng.nextBoolean(); // exercise both capacity stages
            if (narrowFirst) {
                vc.preferNarrowCells();
            }
            List<Integer> kept = new ArrayList<>();
            for (int t : c.sinks()) {
                List<Integer> trial = new ArrayList<>(kept);
                trial.add(t);
                int[] sinks = trial.stream().mapToInt(Integer::intValue).toArray();
                boolean fits = bruteForce(c.map(), c.source(), sinks, budget) != null;
                assertEquals(fits, vc.tryAddSink(t), "round " + round + " sink " + t);
                if (fits) {
                    kept.add(t);
                } else {
                    rejected++;
                }
                int[] now = kept.stream().mapToInt(Integer::intValue).toArray();
                int[] cut = vc.cutCells();
                int[] brute = bruteForce(c.map(), c.source(), now, budget);
                assertEquals(brute.length, cut.length, "round " + round);
                assertEquals(cut.length, vc.cutSize());
                if (narrowFirst) {
                    assertEquals(neighbourSum(c.map(), brute), neighbourSum(c.map(), cut), "round " + round);
                }
                assertTrue(seals(c.map(), c.source(), now, cut));
                for (int s : c.sinks()) {
                    assertEquals(kept.contains(s), vc.isSink(s));
                }
            }
        }
        assertTrue(rejected > 10, "too few rejections to exercise the undo: " + rejected);
    }

    @Test
    void weightsFromTheStartKeepTheSinksAndTheCutOfTwoStages() {
        // CutPlanner's order (narrow-cell weights set by the reset, one network reused) against the two
        // stages (sinks by cells, then the weights): the same sinks kept, the same cut
        SplittableRandom rng = new SplittableRandom(23);
        int rejected = 0;
        for (int round = 0; round < 200; round++) {
            Case c = randomCase(rng);
            int budget = 1 + rng.nextInt(3);
            VertexCut twoStages = new VertexCut(c.map(), c.source(), budget);
            VertexCut reused = new VertexCut(c.map());
            reused.reset(c.source(), budget, true);
            for (int t : c.sinks()) {
                boolean kept = twoStages.tryAddSink(t);
                assertEquals(kept, reused.tryAddSink(t), "round " + round + " sink " + t);
                rejected += kept ? 0 : 1;
            }
            twoStages.preferNarrowCells();
            assertEquals(twoStages.flow(), reused.flow(), "round " + round);
            assertArrayEquals(twoStages.cutCells(), reused.cutCells(), "round " + round);
            // and a second cut on the reused network is as on a new one
            reused.reset(c.source(), budget, true);
            for (int t : c.sinks()) {
                reused.tryAddSink(t);
            }
            assertArrayEquals(twoStages.cutCells(), reused.cutCells(), "round " + round + " again");
        }
        assertTrue(rejected > 10, "too few rejections: " + rejected);
    }

    @Test
    void theCutGoesThroughTheDoorNotTheCellsBesideIt() {
        // Source at (1,1), target at (6,2). The door (4,1) and its in-line neighbours (3,1), (5,1) each cut
        // the rooms apart on their own; the door, with two passable neighbours, is the narrowest.
        GridMap map = GridMap.fromRows("door",
                "@@@@@@@@@",
                "@.......@",
                "@...@...@",
                "@...@...@",
                "@@@@@@@@@");
        boolean[] source = new boolean[map.cells()];
        source[map.cell(1, 1)] = true;
        VertexCut vc = new VertexCut(map, source, 3);
        assertTrue(vc.tryAddSink(map.cell(6, 2)));
        vc.preferNarrowCells();
        assertArrayEquals(new int[] {map.cell(4, 1)}, vc.cutCells());
    }

    @Test
    void amongEquallyNarrowCutsTheOneNearestTheTargetsIsTaken() {
        // Every cell of the corridor (4..8, 2) is a one-cell cut with two neighbours.
        GridMap map = GridMap.fromRows("corridor",
                "@@@@@@@@@@@@@",
                "@...@@@@@...@",
                "@...........@",
                "@...@@@@@...@",
                "@@@@@@@@@@@@@");
        boolean[] source = new boolean[map.cells()];
        source[map.cell(2, 2)] = true;
        VertexCut vc = new VertexCut(map, source, 2);
        assertTrue(vc.tryAddSink(map.cell(10, 2)));
        vc.preferNarrowCells();
        assertArrayEquals(new int[] {map.cell(8, 2)}, vc.cutCells());
        assertEquals(1, vc.cutSize());
    }

    @Test
    void aSinkThatWouldBreakTheBudgetIsUndoneExactly() {
        // Two rooms, each behind a one-cell door; budget 1: the second room does not fit.
        GridMap map = GridMap.fromRows("two doors",
                "@@@@@@@@@",
                "@.@@@@@.@",
                "@.@@@@@.@",
                "@.......@",
                "@.......@",
                "@@@@@@@@@");
        boolean[] source = new boolean[map.cells()];
        source[map.cell(4, 4)] = true;
        VertexCut vc = new VertexCut(map, source, 1);
        assertTrue(vc.tryAddSink(map.cell(1, 1)));
        long flow = vc.flow();
        int[] cut = vc.cutCells();
        assertFalse(vc.tryAddSink(map.cell(7, 1)));
        assertFalse(vc.isSink(map.cell(7, 1)));
        assertEquals(flow, vc.flow());
        assertArrayEquals(cut, vc.cutCells());
        assertTrue(vc.tryAddSink(map.cell(1, 2)), "a second target behind the same cut costs nothing");
        assertEquals(1, vc.cutSize());
    }
}
