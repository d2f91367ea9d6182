package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;

/**
 * A small instance drawn as ASCII in a test: {@code .} free, {@code @} blocked, {@code a} an attacker's
 * start, {@code t} a target (both numbered in reading order), {@code 0}-{@code 9} the start of the
 * defender with that index. Letters and digits stand on free cells.
 */
final class Drawing {
    final GridMap map;
    final int[] attackers;
    final int[] targets;
    final int[] defenders;

    Drawing(String... rows) {
        String[] plain = new String[rows.length];
        List<Integer> a = new ArrayList<>();
        List<Integer> t = new ArrayList<>();
        int[] d = new int[10];
        Arrays.fill(d, -1);
        int width = rows[0].length();
        int nd = 0;
        for (int y = 0; y < rows.length; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < rows[y].length(); x++) {
                char ch = rows[y].charAt(x);
                int cell = y * width + x;
                if (ch == 'a') {
                    a.add(cell);
                } else if (ch == 't') {
                    t.add(cell);
                } else if (ch >= '0' && ch <= '9') {
                    d[ch - '0'] = cell;
                    nd = Math.max(nd, ch - '0' + 1);
                }
                sb.append(ch == '@' ? '@' : '.');
            }
            plain[y] = sb.toString();
        }
        for (int i = 0; i < nd; i++) {
            if (d[i] < 0) {
                throw new IllegalArgumentException("defender " + i + " is not drawn");
            }
        }
        map = GridMap.fromRows("drawing", plain);
        attackers = a.stream().mapToInt(Integer::intValue).toArray();
        targets = t.stream().mapToInt(Integer::intValue).toArray();
        defenders = Arrays.copyOf(d, nd);
    }

    DefenderView view() {
        return new DefenderView(map, defenders, attackers, targets);
    }

    int cell(int x, int y) {
        return map.cell(x, y);
    }

    /** Cells given as x0, y0, x1, y1, ... */
    int[] cells(int... xy) {
        int[] out = new int[xy.length / 2];
        for (int i = 0; i < out.length; i++) {
            out[i] = map.cell(xy[2 * i], xy[2 * i + 1]);
        }
        return out;
    }
}
