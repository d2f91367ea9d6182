package org.areaprotection.experiment;

import java.util.EnumMap;
import java.util.Map;

/** Hand-made result rows, by column name. */
public final class RowsForTests {
    private RowsForTests() {
    }

    public static ResultsCsv.Row row(String map, String placement, String ratio, int attackers, int defenders, String strategy, long seed,
            int steps, int arrived, String arrivals) {
        Map<Column, String> f = new EnumMap<>(Column.class);
        f.put(Column.MAP, map);
        f.put(Column.PLACEMENT, placement);
        f.put(Column.RATIO, ratio);
        f.put(Column.ATTACKERS, Integer.toString(attackers));
        f.put(Column.DEFENDERS, Integer.toString(defenders));
        f.put(Column.STRATEGY, strategy);
        f.put(Column.SEED, Long.toString(seed));
        f.put(Column.STEPS, Integer.toString(steps));
        f.put(Column.ARRIVED, Integer.toString(arrived));
        f.put(Column.DISTANCE_SUM, "0");
        f.put(Column.CAPTURED_STEPS, "0");
        f.put(Column.ARRIVAL_STEPS, arrivals);
        return ResultsCsv.Row.of(f);
    }

    /** A row of a two-sided run: as {@link #row}, with the attackers' strategy. */
    public static ResultsCsv.Row row(String map, String placement, String ratio, String strategy, String attackerStrategy, long seed,
            int arrived) {
        Map<Column, String> f = new EnumMap<>(Column.class);
        f.put(Column.MAP, map);
        f.put(Column.PLACEMENT, placement);
        f.put(Column.RATIO, ratio);
        f.put(Column.ATTACKERS, "100");
        f.put(Column.DEFENDERS, "100");
        f.put(Column.STRATEGY, strategy);
        f.put(Column.SEED, Long.toString(seed));
        f.put(Column.STEPS, "150");
        f.put(Column.ARRIVED, Integer.toString(arrived));
        f.put(Column.DISTANCE_SUM, "0");
        f.put(Column.CAPTURED_STEPS, "0");
        f.put(Column.ARRIVAL_STEPS, "");
        f.put(Column.ATTACKER_STRATEGY, attackerStrategy);
        return ResultsCsv.Row.of(f);
    }
}
