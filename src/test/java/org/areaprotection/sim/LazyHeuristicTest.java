package org.areaprotection.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.move.MoverParameters;
import org.areaprotection.grid.Rect;
import org.areaprotection.strategy.Strategies;
import org.junit.jupiter.api.Test;
import org.areaprotection.testing.Slow;

/**
 * The mover's heuristic comes from a BFS field per goal on small runs and, with {@code move.lazyExact},
 * from lazily computed distances on large ones ({@code move.fieldBudget}). Both are the exact distances,
 * so every plan must be the same byte for byte whichever is used.
 */
@Slow
class LazyHeuristicTest {

    private static String plan(Instance inst, String strategy, long seed, Params params) {
        return PlanFile.format(new Simulation(inst, Strategies.create(strategy, Params.empty()), seed).params(params).recording(true).run());
    }

    @Test
    void lazyDistancesGiveTheSamePlansAsFields() {
        SplittableRandom rng = new SplittableRandom(77);
        Params lazy = Params.of(Map.of(MoverParameters.FIELD_BUDGET.key(), "0", MoverParameters.LAZY_EXACT.key(), "true"));
        int compared = 0;
        for (int i = 0; i < 12; i++) {
            int w = 20 + rng.nextInt(30);
            int h = 15 + rng.nextInt(25);
            boolean[] p = new boolean[w * h];
            double obstacles = 0.05 + 0.25 * rng.nextDouble();
            for (int c = 0; c < p.length; c++) {
                p[c] = rng.nextDouble() >= obstacles;
            }
            GridMap map = new GridMap("lazy-" + i, w, h, p);
            Rect left = new Rect(0, 0, w / 3, h - 1);
            Rect right = new Rect(w - 1 - w / 4, 0, w - 1, h - 1);
            Rect middle = new Rect(w / 3 + 1, 0, w - 2 - w / 4, h - 1);
            int m = 5 + rng.nextInt(Math.max(1, right.freeCells(map).length / 2));
            int n = 3 + rng.nextInt(Math.max(1, middle.freeCells(map).length / 3));
            Instance inst = InstanceGenerator.generate(map, new Placement(left, i % 2 == 0 ? left : middle, right), m, n, 60, i);
            for (String strategy : List.of("random", "greedy", "bottleneck", "min-cut", "multi-stage")) {
                String withFields = plan(inst, strategy, i, Params.empty());
                String withLazy = plan(inst, strategy, i, lazy);
                assertEquals(withFields, withLazy, strategy + " on map " + i);
                compared++;
            }
        }
        assertEquals(60, compared);
    }

    @Test
    void theBudgetParameterIsChecked() {
        GridMap map = GridMap.fromRows("t", "....", "....");
        Instance inst = new Instance(map, new int[] {0}, new int[] {3}, new int[] {4}, 5);
        Params bad = Params.of(Map.of(MoverParameters.FIELD_BUDGET.key(), "-1"));
        org.junit.jupiter.api.Assertions.assertThrows(org.areaprotection.InputException.class,
                () -> new Simulation(inst, Strategies.create("random", Params.empty()), 1).params(bad).run());
        assertFalse(plan(inst, "random", 1, Params.of(Map.of(MoverParameters.FIELD_BUDGET.key(), "0"))).isEmpty());
    }
}
