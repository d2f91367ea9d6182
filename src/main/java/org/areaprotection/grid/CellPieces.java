package org.areaprotection.grid;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Splits a set of cells into its 8-connected pieces (cells touching by an edge or a corner): the doors
 * of a cut, one piece each. Its two per-cell mark arrays are allocated once and left clear after every
 * call, so a call costs O(set), not O(cells). Not thread-safe.
 */
public final class CellPieces {
    private final GridMap map;
    private final boolean[] inSet;
    private final boolean[] done;

    public CellPieces(GridMap map) {
        this.map = map;
        inSet = new boolean[map.cells()];
        done = new boolean[map.cells()];
    }

    /**
     * The 8-connected pieces of {@code cells} (distinct cells of the map), each sorted, pieces in the
     * order of their first cell in {@code cells}.
     */
    public List<int[]> of(int[] cells) {
        List<int[]> pieces = new ArrayList<>();
        if (cells.length == 0) {
            return pieces;
        }
        int w = map.width();
        for (int c : cells) {
            inSet[c] = true;
        }
        int[] stack = new int[cells.length];
        for (int c0 : cells) {
            if (done[c0]) {
                continue;
            }
            int size = 0;
            int top = 0;
            stack[top++] = c0;
            done[c0] = true;
            int[] piece = new int[cells.length];
            while (top > 0) {
                int c = stack[--top];
                piece[size++] = c;
                int x = c % w;
                int y = c / w;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int nx = x + dx;
                        int ny = y + dy;
                        if ((dx != 0 || dy != 0) && map.inside(nx, ny)) {
                            int nc = ny * w + nx;
                            if (inSet[nc] && !done[nc]) {
                                done[nc] = true;
                                stack[top++] = nc;
                            }
                        }
                    }
                }
            }
            int[] g = Arrays.copyOf(piece, size);
            Arrays.sort(g);
            pieces.add(g);
        }
        for (int c : cells) {
            inSet[c] = false;
            done[c] = false;
        }
        return pieces;
    }
}
