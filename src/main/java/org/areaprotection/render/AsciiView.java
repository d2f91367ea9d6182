package org.areaprotection.render;

import java.util.Objects;
import org.areaprotection.grid.GridMap;

/**
 * The configuration after a step of a {@link RunScene} as plain text for a terminal: a caption line
 * ({@code step S/T arrived K/M}), one text row per map row, and a legend line. One character per cell,
 * the most telling thing on it first:
 * <pre>
 *   X  an arrived attacker on its captured target      a  a moving attacker
 *   D  a defender standing on a target                  d  a defender elsewhere
 *   +  a free target                                    o  a defender's goal, free, not a target
 *   :  a free cell of a strategy's group (bottleneck)   @  an obstacle       .  a free cell
 * </pre>
 * Meant for small maps: {@link #MAX_WIDTH} columns at most.
 */
public final class AsciiView {
    /** Widest map drawn; wider ones belong in a PNG. */
    public static final int MAX_WIDTH = 200;
    /** The legend line printed under the map. */
    public static final String LEGEND = "legend: a attacker, X arrived attacker (captured target), d defender, D defender on a target, "
            + "+ target, o defender's goal, : bottleneck cell, @ obstacle, . free";

    private AsciiView() {
    }

    /**
     * The text of the configuration after {@code step} (0 = start), lines ending in {@code '\n'}.
     *
     * @throws IllegalArgumentException for a step outside 0..T or a map wider than {@link #MAX_WIDTH}
     */
    public static String draw(RunScene scene, int step) {
        Objects.requireNonNull(scene, "scene");
        scene.checkStep(step);
        GridMap map = scene.map();
        if (map.width() > MAX_WIDTH) {
            throw new IllegalArgumentException("the map is " + map.width() + " columns wide; the terminal view draws at most " + MAX_WIDTH);
        }
        int cells = map.cells();
        char[] view = new char[cells];
        for (int c = 0; c < cells; c++) {
            view[c] = map.isPassable(c) ? '.' : '@';
        }
        for (int i = 0; i < scene.groupCount(); i++) {
            for (int c : scene.groupView(i)) {
                view[c] = ':';
            }
        }
        for (int g : scene.defenderGoals()) {
            view[g] = 'o';
        }
        boolean[] target = new boolean[cells];
        for (int a = 0; a < scene.attackers(); a++) {
            target[scene.target(a)] = true;
            view[scene.target(a)] = '+';
        }
        int m = scene.attackers();
        int arrived = 0;
        for (int a = 0; a < m; a++) {
            int c = scene.cell(step, a);
            if (c == scene.target(a)) {
                view[c] = 'X';
                arrived++;
            } else {
                view[c] = 'a';
            }
        }
        for (int d = 0; d < scene.defenders(); d++) {
            int c = scene.cell(step, m + d);
            view[c] = target[c] ? 'D' : 'd';
        }
        StringBuilder sb = new StringBuilder(cells + map.height() + 200);
        sb.append("step ").append(step).append('/').append(scene.steps())
                .append(" arrived ").append(arrived).append('/').append(m).append('\n');
        for (int y = 0; y < map.height(); y++) {
            sb.append(view, y * map.width(), map.width()).append('\n');
        }
        sb.append(LEGEND).append('\n');
        return sb.toString();
    }
}
