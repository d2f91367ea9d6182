package org.areaprotection.strategy;

import java.util.Arrays;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/** Shared pieces of allocation: placing defenders beyond the number of targets. */
final class Goals {
    private Goals() {
    }

    /**
     * The {@code count} passable cells nearest to the target set (multi-source BFS distance, ties to the
     * lower cell index) that are not already {@code used}. Used for defenders beyond the number of
     * targets. Fewer are returned if the map has no more reachable cells.
     */
    static int[] nearestFreeCells(GridMap map, int[] targets, boolean[] used, int count) {
        int[] dist = DistanceFields.bfs(map, targets, new int[map.cells()], new int[map.cells()]);
        // order cells by (distance, index) without boxing: bucket by distance
        int max = 0;
        for (int d : dist) {
            if (d != DistanceFields.UNREACHABLE && d > max) {
                max = d;
            }
        }
        int[] out = new int[count];
        int n = 0;
        for (int d = 0; d <= max && n < count; d++) {
            for (int c = 0; c < dist.length && n < count; c++) {
                if (dist[c] == d && !used[c]) {
                    out[n++] = c;
                    used[c] = true;
                }
            }
        }
        return Arrays.copyOf(out, n);
    }
}
