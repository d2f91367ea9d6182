package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.List;
import org.areaprotection.grid.GridMap;

/**
 * A situation drawn as ASCII in a test: {@code a} attackers' starts, {@code d} defenders' starts (in
 * reading order), {@code t} targets; any count of each. Everything else as in a .map file.
 */
record Drawn(GridMap map, int[] attackers, int[] defenders, int[] targets) {
    static Drawn of(String... rows) {
        String[] clean = new String[rows.length];
        List<Integer> a = new ArrayList<>();
        List<Integer> d = new ArrayList<>();
        List<Integer> t = new ArrayList<>();
        int w = rows[0].length();
        for (int y = 0; y < rows.length; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < rows[y].length(); x++) {
                char c = rows[y].charAt(x);
                switch (c) {
                    case 'a' -> a.add(y * w + x);
                    case 'd' -> d.add(y * w + x);
                    case 't' -> t.add(y * w + x);
                    default -> { }
                }
                sb.append(c == 'a' || c == 'd' || c == 't' ? '.' : c);
            }
            clean[y] = sb.toString();
        }
        return new Drawn(GridMap.fromRows("drawn", clean), ints(a), ints(d), ints(t));
    }

    DefenderView view() {
        return new DefenderView(map, defenders, attackers, targets);
    }

    int cell(int x, int y) {
        return map.cell(x, y);
    }

    private static int[] ints(List<Integer> l) {
        return l.stream().mapToInt(Integer::intValue).toArray();
    }
}
