package org.areaprotection.scenario;

import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.scenario.ScenarioLines.Line;
import org.areaprotection.sim.Placement;

/**
 * The rules of a scenario's rectangles: read from a line and on the map, moved by a sweep and still on
 * the map, {@code overlap} and {@code separated} placements as their names say, and room for every
 * team's agents whatever the seed. Each failure is an {@link InputException} naming the line at fault.
 */
final class PlacementRules {
    private PlacementRules() {
    }

    /** The rectangle {@code x0,y0,x1,y1} of line {@code l}: four integers, corners in order, on the map. */
    static Rect rect(ScenarioLines lines, Line l, GridMap map) {
        String[] parts = l.value().split(",", -1);
        if (parts.length != 4) {
            throw lines.at(l, l.valueColumn(), "expected a rectangle x0,y0,x1,y1 (inclusive corners, x = column, y = row), found '"
                    + l.value() + "'");
        }
        int[] v = new int[4];
        int col = l.valueColumn();
        for (int i = 0; i < 4; i++) {
            String s = parts[i].strip();
            long n = lines.number(l, s, col);
            if (n < Integer.MIN_VALUE || n > Integer.MAX_VALUE) {
                throw lines.at(l, col, "'" + s + "' is out of range");
            }
            v[i] = (int) n;
            col += parts[i].length() + 1;
        }
        if (v[2] < v[0] || v[3] < v[1]) {
            throw lines.at(l, l.valueColumn(), "rectangle " + l.value() + ": x1,y1 must not be smaller than x0,y0");
        }
        Rect r = new Rect(v[0], v[1], v[2], v[3]);
        if (!r.fits(map)) {
            throw lines.at(l, l.valueColumn(), "rectangle " + r + " is off the map " + map.name() + " (" + map.width() + " x "
                    + map.height() + ": x in 0.." + (map.width() - 1) + ", y in 0.." + (map.height() - 1) + ")");
        }
        return r;
    }

    /** {@code r} moved {@code d} times by the sweep vector {@code v}; still on the map, else the distances line is at fault. */
    static Rect move(ScenarioLines lines, Rect r, int[] v, int d, GridMap map, String m, String p, int role) {
        Rect moved = new Rect(r.x0() + v[0] * d, r.y0() + v[1] * d, r.x1() + v[0] * d, r.y1() + v[1] * d);
        if (!moved.fits(map)) {
            Line dl = lines.get("sweep." + p + ".distances");
            throw lines.at(dl, dl.valueColumn(), "at distance " + d + " the " + ScenarioParser.ROLES[role] + " rectangle of map '" + m
                    + "' moves to " + moved + ", off the map (" + map.width() + " x " + map.height() + ")");
        }
        return moved;
    }

    /** docs/model.md §6: overlap means equal team rectangles, separated means disjoint ones. */
    static void checkPlacementKind(ScenarioLines lines, String p, Rect[] rects, Line[] rectLines) {
        if (p.equals("overlap") && !rects[0].equals(rects[1])) {
            throw lines.at(rectLines[1], rectLines[1].valueColumn(), "placement 'overlap' needs the defenders' rectangle equal to the "
                    + "attackers' (" + rects[0] + ")");
        }
        if (p.equals("separated") && rects[0].intersects(rects[1])) {
            throw lines.at(rectLines[1], rectLines[1].valueColumn(), "placement 'separated' needs the defenders' rectangle disjoint "
                    + "from the attackers' (" + rects[0] + ")");
        }
    }

    /**
     * Worst case over all seeds of the generator's draws (attackers, then defenders, then targets, each
     * from the free cells of its rectangle not used yet): fails when some seed could run out of cells.
     */
    static void capacity(ScenarioLines lines, GridMap map, Placement pl, int m, int n, Line[] rectLines, String mapName,
            String label) {
        Rect a = pl.attackers();
        Rect d = pl.defenders();
        Rect t = pl.targets();
        int freeA = a.freeCells(map).length;
        if (freeA < m) {
            throw lines.at(rectLines[0], rectLines[0].valueColumn(), "map '" + mapName + "' placement '" + label + "': attackers' rectangle "
                    + a + " has " + freeA + " free cells, too few for " + m + " attackers");
        }
        int freeD = 0;
        int sharedAD = 0;
        for (int c : d.freeCells(map)) {
            freeD++;
            if (a.contains(map.x(c), map.y(c))) {
                sharedAD++;
            }
        }
        int leftD = freeD - Math.min(sharedAD, m);
        if (leftD < n) {
            throw lines.at(rectLines[1], rectLines[1].valueColumn(), "map '" + mapName + "' placement '" + label + "': defenders' rectangle "
                    + d + " has " + freeD + " free cells" + (sharedAD > 0 ? ", " + Math.min(sharedAD, m) + " of which attackers may take" : "")
                    + ", too few for " + n + " defenders");
        }
        int freeT = 0;
        int inA = 0;
        int inD = 0;
        int inEither = 0;
        for (int c : t.freeCells(map)) {
            freeT++;
            boolean ia = a.contains(map.x(c), map.y(c));
            boolean id = d.contains(map.x(c), map.y(c));
            inA += ia ? 1 : 0;
            inD += id ? 1 : 0;
            inEither += ia || id ? 1 : 0;
        }
        int used = Math.min(inEither, Math.min(inA, m) + Math.min(inD, n));
        if (freeT - used < m) {
            throw lines.at(rectLines[2], rectLines[2].valueColumn(), "map '" + mapName + "' placement '" + label + "': targets' rectangle "
                    + t + " has " + freeT + " free cells" + (used > 0 ? ", " + used + " of which starts may take" : "")
                    + ", too few for " + m + " targets");
        }
    }
}
