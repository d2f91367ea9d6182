package org.areaprotection.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.areaprotection.report.TuningReport;
import org.junit.jupiter.api.Test;

class TuningTest {
    private static final List<Tuning.Axis> GRID = List.of(new Tuning.Axis("bottleneck.radius", List.of("4", "8")),
            new Tuning.Axis("move.repairAfter", List.of("2", "5", "9")));

    @Test
    void settingsAreTheDefaultThenTheGridLastAxisFastest() {
        Params base = Params.empty().with("bottleneck.rejectFalse", "false");
        List<Tuning.Setting> s = Tuning.settings("bottleneck", base, GRID);
        assertEquals(List.of("bottleneck", "bottleneck[radius=4 move.repairAfter=2]", "bottleneck[radius=4 move.repairAfter=5]",
                "bottleneck[radius=4 move.repairAfter=9]", "bottleneck[radius=8 move.repairAfter=2]",
                "bottleneck[radius=8 move.repairAfter=5]", "bottleneck[radius=8 move.repairAfter=9]"),
                s.stream().map(Tuning.Setting::label).toList());
        assertEquals(base, s.get(0).params());
        assertEquals(Map.of("bottleneck.rejectFalse", "false", "bottleneck.radius", "8", "move.repairAfter", "5"), s.get(5).params().asMap());
        assertEquals(List.of("bottleneck.radius", "move.repairAfter"), List.copyOf(s.get(5).values().keySet()));
    }

    @Test
    void bestIsTheLowestMeanAndTiesGoToTheEarlierCandidate() {
        List<Tuning.Setting> s = Tuning.settings("bottleneck", Params.empty(), GRID);
        List<Tuning.Score> scores = List.of(score(s.get(0), 30), score(s.get(1), 29), score(s.get(2), 31), score(s.get(3), 29),
                score(s.get(4), 40), score(s.get(5), 29), score(s.get(6), 35));
        assertSame(scores.get(1), TuningScores.best(scores));
        assertEquals(List.of(1, 3, 5, 0, 2, 6, 4), TuningReport.ranked(scores).stream().map(scores::indexOf).toList());
        List<Tuning.Score> tie = List.of(score(s.get(0), 29), score(s.get(1), 29), score(s.get(2), 30));
        assertSame(tie.get(0), TuningScores.best(tie), "the default wins a tie");
        // A lower mean wins even with the same sum, over more runs.
        Tuning.Score third = new Tuning.Score(s.get(1), 3_000_000, 1_000_000, 0);
        Tuning.Score nearlyThird = new Tuning.Score(s.get(2), 3_000_001, 1_000_000, 0);
        assertSame(nearlyThird, TuningScores.best(List.of(third, nearlyThird)));
    }

    @Test
    void badGridsAreInputErrors() {
        assertThrows(InputException.class, () -> Tuning.checkGrid("bottleneck", List.of()));
        assertThrows(InputException.class, () -> Tuning.checkGrid("bottleneck", List.of(new Tuning.Axis("radius", List.of("4")))));
        assertThrows(InputException.class, () -> Tuning.checkGrid("bottleneck", List.of(new Tuning.Axis("bottleneck.radius", List.of("4 8")))));
        assertThrows(InputException.class, () -> Tuning.checkGrid("greedy", List.of(new Tuning.Axis("bottleneck.radius", List.of("4")))));
        Tuning.checkGrid("greedy", List.of(new Tuning.Axis("move.avoidSettled", List.of("true", "false"))));
        assertThrows(InputException.class, () -> Tuning.checkSeeds(new long[] {1, 2}, new long[] {2, 3}));
        assertThrows(InputException.class, () -> Tuning.checkSeeds(new long[] {}, new long[] {2, 3}));
        assertEquals(16, Tuning.settings("bottleneck", Params.empty(), Tuning.defaultGrid("bottleneck")).size() - 1);
    }

    private static Tuning.Score score(Tuning.Setting s, long arrived) {
        return new Tuning.Score(s, 6, arrived, 1.0);
    }
}
