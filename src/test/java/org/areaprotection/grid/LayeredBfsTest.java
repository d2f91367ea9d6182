package org.areaprotection.grid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class LayeredBfsTest {
    @Test
    void layersAreTheDistanceFieldsLevelsOnRandomMapsAndReuseLeavesNoTrace() {
        SplittableRandom rng = new SplittableRandom(3);
        for (int round = 0; round < 50; round++) {
            int w = 1 + rng.nextInt(70);
            int h = 1 + rng.nextInt(70);
            boolean[] p = new boolean[w * h];
            for (int c = 0; c < p.length; c++) {
                p[c] = rng.nextDouble() > 0.35;
            }
            GridMap map = new GridMap("r", w, h, p);
            LayeredBfs bfs = new LayeredBfs(map);
            for (int search = 0; search < 5; search++) { // the same object, search after search
                int source = rng.nextInt(map.cells());
                int[] field = DistanceFields.bfs(map, source, new int[map.cells()], new int[map.cells()]);
                int[] seen = new int[map.cells()];
                bfs.start(source);
                int reached = 0;
                do {
                    for (int i = 0; i < bfs.layerSize(); i++) {
                        int c = bfs.layerCell(i);
                        assertEquals(field[c], bfs.distance(), "cell " + c);
                        seen[c]++;
                        reached++;
                    }
                } while (bfs.nextLayer());
                assertEquals(0, bfs.layerSize());
                assertEquals(reached, bfs.reachedCount());
                for (int c = 0; c < map.cells(); c++) {
                    assertEquals(field[c] == DistanceFields.UNREACHABLE ? 0 : 1, seen[c], "each reachable cell once: " + c);
                }
                for (int i = 0; i < bfs.reachedCount(); i++) {
                    assertTrue(field[bfs.reachedCell(i)] != DistanceFields.UNREACHABLE);
                }
            }
        }
    }

    @Test
    void aSearchFromSeveralSourcesHasTheMultiSourceFieldsLayers() {
        SplittableRandom rng = new SplittableRandom(5);
        for (int round = 0; round < 40; round++) {
            int w = 1 + rng.nextInt(50);
            int h = 1 + rng.nextInt(50);
            boolean[] p = new boolean[w * h];
            for (int c = 0; c < p.length; c++) {
                p[c] = rng.nextDouble() > 0.35;
            }
            GridMap map = new GridMap("r", w, h, p);
            LayeredBfs bfs = new LayeredBfs(map);
            bfs.start(rng.nextInt(map.cells())); // a previous search leaves no trace
            while (bfs.nextLayer()) {
                // run it out
            }
            int[] sources = new int[1 + rng.nextInt(6)];
            for (int i = 0; i < sources.length; i++) {
                sources[i] = rng.nextInt(map.cells()); // repeats and blocked cells among them
            }
            int[] field = DistanceFields.bfs(map, sources, new int[map.cells()], new int[map.cells()]);
            int[] seen = new int[map.cells()];
            bfs.start(sources);
            do {
                for (int i = 0; i < bfs.layerSize(); i++) {
                    int c = bfs.layerCell(i);
                    assertEquals(field[c], bfs.distance(), "cell " + c);
                    seen[c]++;
                }
            } while (bfs.nextLayer());
            for (int c = 0; c < map.cells(); c++) {
                assertEquals(field[c] == DistanceFields.UNREACHABLE ? 0 : 1, seen[c], "each reachable cell once: " + c);
            }
        }
        LayeredBfs bfs = new LayeredBfs(GridMap.fromRows("m", "..."));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> bfs.start(new int[] {0, 3}));
    }

    @Test
    void aBlockedSourceHasAnEmptySearch() {
        GridMap map = GridMap.fromRows("m", ".@.");
        LayeredBfs bfs = new LayeredBfs(map);
        bfs.start(1);
        assertEquals(0, bfs.layerSize());
        assertFalse(bfs.nextLayer());
        bfs.start(0);
        assertEquals(1, bfs.layerSize());
        assertFalse(bfs.nextLayer(), "the wall cuts (0,0) off");
    }
}
