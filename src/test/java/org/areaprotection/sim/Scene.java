package org.areaprotection.sim;

import java.util.ArrayList;
import java.util.List;
import org.areaprotection.grid.GridMap;

/**
 * A small instance drawn as ASCII in a test: {@code a} attackers' starts and {@code t} their targets,
 * matched in reading order (the i-th {@code a} aims at the i-th {@code t}); {@code d} defenders' starts
 * in reading order; everything else as in a .map file.
 */
public final class Scene {
    private Scene() {
    }

    public static Instance of(int steps, String... rows) {
        String[] clean = new String[rows.length];
        List<Integer> a = new ArrayList<>();
        List<Integer> t = new ArrayList<>();
        List<Integer> d = new ArrayList<>();
        int w = rows[0].length();
        for (int y = 0; y < rows.length; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < rows[y].length(); x++) {
                char c = rows[y].charAt(x);
                int cell = y * w + x;
                switch (c) {
                    case 'a' -> a.add(cell);
                    case 't' -> t.add(cell);
                    case 'd' -> d.add(cell);
                    default -> { }
                }
                sb.append(c == 'a' || c == 't' || c == 'd' ? '.' : c);
            }
            clean[y] = sb.toString();
        }
        GridMap map = GridMap.fromRows("scene", clean);
        return new Instance(map, ints(a), ints(t), ints(d), steps);
    }

    private static int[] ints(List<Integer> l) {
        return l.stream().mapToInt(Integer::intValue).toArray();
    }
}
