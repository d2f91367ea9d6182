package org.areaprotection.testing;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.strategy.DefenderView;

/**
 * A small map and instance drawn as ASCII in a test, the one convention of the test suite:
 * <ul>
 * <li>{@code a} an attacker's start and {@code t} a target, each numbered in reading order (row by row, left
 *     to right); attacker i aims at target i;</li>
 * <li>{@code d} a defender's start, numbered in reading order, or {@code 0}-{@code 9} the start of the
 *     defender with that index (a drawing uses one of the two forms);</li>
 * <li>every other character as in a MovingAI {@code .map} row ({@code .} free, {@code @} wall, ...); the
 *     letters and digits above stand on free cells.</li>
 * </ul>
 */
public final class Drawing {
    private final GridMap map;
    private final int[] attackers;
    private final int[] targets;
    private final int[] defenders;

    private Drawing(GridMap map, int[] attackers, int[] targets, int[] defenders) {
        this.map = map;
        this.attackers = attackers;
        this.targets = targets;
        this.defenders = defenders;
    }

    /** Reads the rows (all of one length); throws {@link IllegalArgumentException} on a drawing that breaks the convention. */
    public static Drawing of(String... rows) {
        String[] plain = new String[rows.length];
        List<Integer> a = new ArrayList<>();
        List<Integer> t = new ArrayList<>();
        List<Integer> lettered = new ArrayList<>();
        int[] numbered = new int[10];
        Arrays.fill(numbered, -1);
        int count = 0;
        int width = rows[0].length();
        for (int y = 0; y < rows.length; y++) {
            StringBuilder sb = new StringBuilder();
            for (int x = 0; x < rows[y].length(); x++) {
                char ch = rows[y].charAt(x);
                int cell = y * width + x;
                boolean agent = true;
                if (ch == 'a') {
                    a.add(cell);
                } else if (ch == 't') {
                    t.add(cell);
                } else if (ch == 'd') {
                    lettered.add(cell);
                } else if (ch >= '0' && ch <= '9') {
                    if (numbered[ch - '0'] >= 0) {
                        throw new IllegalArgumentException("defender " + ch + " is drawn twice");
                    }
                    numbered[ch - '0'] = cell;
                    count = Math.max(count, ch - '0' + 1);
                } else {
                    agent = false;
                }
                sb.append(agent ? '.' : ch);
            }
            plain[y] = sb.toString();
        }
        if (count > 0 && !lettered.isEmpty()) {
            throw new IllegalArgumentException("draw defenders either as d or as digits, not both");
        }
        for (int i = 0; i < count; i++) {
            if (numbered[i] < 0) {
                throw new IllegalArgumentException("defender " + i + " is not drawn");
            }
        }
        int[] d = count > 0 ? Arrays.copyOf(numbered, count) : ints(lettered);
        return new Drawing(GridMap.fromRows("drawing", plain), ints(a), ints(t), d);
    }

    public GridMap map() {
        return map;
    }

    /** The attackers' starts (a copy). */
    public int[] attackers() {
        return attackers.clone();
    }

    /** The targets (a copy); target i belongs to attacker i. */
    public int[] targets() {
        return targets.clone();
    }

    /** The defenders' starts (a copy). */
    public int[] defenders() {
        return defenders.clone();
    }

    /** The instance drawn, over {@code steps} steps; needs as many targets as attackers. */
    public Instance instance(int steps) {
        return new Instance(map, attackers(), targets(), defenders(), steps);
    }

    /** What the defenders' strategy sees of the drawing. */
    public DefenderView view() {
        return new DefenderView(map, defenders(), attackers(), targets());
    }

    public int cell(int x, int y) {
        return map.cell(x, y);
    }

    /** Cells given as x0, y0, x1, y1, ... */
    public int[] cells(int... xy) {
        int[] out = new int[xy.length / 2];
        for (int i = 0; i < out.length; i++) {
            out[i] = map.cell(xy[2 * i], xy[2 * i + 1]);
        }
        return out;
    }

    private static int[] ints(List<Integer> l) {
        return l.stream().mapToInt(Integer::intValue).toArray();
    }
}
