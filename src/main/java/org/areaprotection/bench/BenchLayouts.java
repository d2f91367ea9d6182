package org.areaprotection.bench;

import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.InstanceGenerator;
import org.areaprotection.sim.Placement;

/**
 * The maps and crowds the mover benchmark plays on: generated large maps, the crowd's two squares, and
 * tiled copies of one crowd (so that trips and density stay constant as the crowd grows). Every layout is
 * a pure function of its arguments and seed.
 */
public final class BenchLayouts {
    private BenchLayouts() {
    }

    /** The map scaled up twice in each direction: each cell becomes a 2 x 2 block, connectivity kept. */
    public static GridMap scaledTwice(GridMap m) {
        int w = m.width() * 2;
        int h = m.height() * 2;
        boolean[] p = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                p[y * w + x] = m.isPassable(x / 2, y / 2);
            }
        }
        return new GridMap(m.name().replace(".map", "") + "-x2", w, h, p);
    }

    /**
     * A generated 1024 x 1024 map with 10% of its cells blocked at random (seeded): large enough for
     * 20,000 agents, open enough that the mover's cost, not the heuristic's error, is what is measured.
     */
    public static GridMap largeRandomMap(int side, double blocked, long seed) {
        java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
        boolean[] p = new boolean[side * side];
        for (int i = 0; i < p.length; i++) {
            p[i] = rng.nextDouble() >= blocked;
        }
        return new GridMap("random-" + side + "-" + Math.round(blocked * 100), side, side, p);
    }

    /**
     * {@code tiles} copies of the 200-agent crowd, one per 100 x 100 tile of the map (tiles in rows, from the
     * top-left corner), each with its own seeded draw; {@code goalsOut[0]} receives the defenders' goals, each
     * a random target of its own tile.
     */
    static Instance tiledInstance(GridMap big, int tiles, int steps, long seed, int[][] goalsOut) {
        int perRow = big.width() / TILE;
        if (tiles > perRow * (big.height() / TILE)) {
            throw new IllegalArgumentException(tiles + " tiles do not fit " + big);
        }
        int[] as = new int[tiles * 100];
        int[] at = new int[tiles * 100];
        int[] ds = new int[tiles * 100];
        int[] dg = new int[tiles * 100];
        java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
        for (int k = 0; k < tiles; k++) {
            int ox = (k % perRow) * TILE;
            int oy = (k / perRow) * TILE;
            Placement local = crowdPlacement(TILE, TILE, (double) big.freeCells() / big.cells(), 100, 100);
            Placement p = new Placement(shift(local.attackers(), ox, oy), shift(local.defenders(), ox, oy), shift(local.targets(), ox, oy));
            Instance one = InstanceGenerator.generate(big, p, 100, 100, steps, rng.nextLong());
            int[] order = permutation(100, rng);
            for (int i = 0; i < 100; i++) {
                as[k * 100 + i] = one.attackerStart(i);
                at[k * 100 + i] = one.attackerTarget(i);
                ds[k * 100 + i] = one.defenderStart(i);
            }
            for (int i = 0; i < 100; i++) {
                dg[k * 100 + i] = at[k * 100 + order[i]];
            }
        }
        goalsOut[0] = dg;
        return new Instance(big, as, at, ds, steps);
    }

    private static final int TILE = 100;

    private static int[] permutation(int n, java.util.SplittableRandom rng) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) {
            p[i] = i;
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = p[i];
            p[i] = p[j];
            p[j] = t;
        }
        return p;
    }

    private static Rect shift(Rect r, int dx, int dy) {
        return new Rect(r.x0() + dx, r.y0() + dy, r.x1() + dx, r.y1() + dy);
    }

    /**
     * Two squares side by side, sized for the crowd: attackers and defenders overlap in the left one,
     * the targets fill the right one, so trips are about one square long whatever the crowd.
     */
    static Placement crowdPlacement(GridMap big, int m, int n) {
        return crowdPlacement(big.width(), big.height(), (double) big.freeCells() / big.cells(), m, n);
    }

    /** The same squares centred in a {@code width x height} area whose cells are free with share {@code free}. */
    static Placement crowdPlacement(int width, int height, double free, int m, int n) {
        int side = (int) Math.ceil(Math.sqrt((m + n) / free * 1.3));
        int tside = (int) Math.ceil(Math.sqrt(m / free * 1.3));
        int x0 = Math.max(0, width / 2 - side - 4);
        int y0 = Math.max(0, height / 2 - side / 2);
        Rect starts = clamp(width, height, x0, y0, side);
        Rect targets = clamp(width, height, width / 2 + 4, height / 2 - tside / 2, tside);
        return new Placement(starts, starts, targets);
    }

    private static Rect clamp(int width, int height, int x0, int y0, int side) {
        x0 = Math.max(0, Math.min(x0, width - side));
        y0 = Math.max(0, Math.min(y0, height - side));
        return new Rect(x0, y0, Math.min(width - 1, x0 + side - 1), Math.min(height - 1, y0 + side - 1));
    }
}
