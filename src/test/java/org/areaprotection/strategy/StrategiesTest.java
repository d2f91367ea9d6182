package org.areaprotection.strategy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.areaprotection.InputException;
import org.areaprotection.Params;
import org.junit.jupiter.api.Test;

/** The registry: the four strategies by name, their parameters, and clear errors. */
class StrategiesTest {
    @Test
    void holdsThePapersFourStrategiesAndOurTwo() {
        assertEquals(List.of("random", "greedy", "strict-greedy", "bottleneck", "min-cut", "multi-stage"), Strategies.names());
        assertEquals("greedy", Strategies.defaultName());
        for (String name : Strategies.names()) {
            assertEquals(name, Strategies.create(name, Params.empty()).name());
        }
    }

    @Test
    void declaresTheBottleneckParameters() {
        assertEquals(List.of("bottleneck.radius", "bottleneck.borderBlocked", "bottleneck.stopAtFirstMiss", "bottleneck.rejectFalse",
                "bottleneck.searchBudget"),
                Strategies.entries().get("bottleneck").parameters().stream().map(org.areaprotection.Parameter::key).toList());
        assertTrue(Strategies.runParameters().containsAll(StrategySettings.Bottleneck.PARAMETERS));
    }

    @Test
    void unknownNameIsOneClearLine() {
        InputException e = assertThrows(InputException.class, () -> Strategies.create("bottelneck", Params.empty()));
        assertEquals("unknown strategy 'bottelneck' (known: random, greedy, strict-greedy, bottleneck, min-cut, multi-stage)", e.getMessage());
    }

    @Test
    void misspeltOrBadParametersAreRejected() {
        InputException e = assertThrows(InputException.class,
                () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.raduis=3")));
        assertEquals("unknown parameter bottleneck.raduis for bottleneck (known: bottleneck.borderBlocked, bottleneck.radius, "
                + "bottleneck.rejectFalse, bottleneck.searchBudget, bottleneck.stopAtFirstMiss)", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.radius=0")));
        assertEquals("parameter bottleneck.radius=0: must be in 1..100", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.radius=x")));
        assertEquals("parameter bottleneck.radius=x: not an integer", e.getMessage());
        e = assertThrows(InputException.class,
                () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.borderBlocked=yes")));
        assertEquals("parameter bottleneck.borderBlocked=yes: expected true or false", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("greedy", Params.empty().with("greedy.k=1")));
        assertTrue(e.getMessage().startsWith("unknown parameter greedy.k (known: bottleneck.borderBlocked, "), e.getMessage());
        // another strategy's key may be given (a batch's parameters serve all its strategies), but must be valid
        assertEquals("greedy", Strategies.create("greedy", Params.empty().with("bottleneck.radius=3")).name());
        e = assertThrows(InputException.class, () -> Strategies.create("greedy", Params.empty().with("bottleneck.radius=NaN")));
        assertEquals("parameter bottleneck.radius=NaN: not an integer", e.getMessage());
        // the mover's keys are checked by the strategy registry and by the simulation alike
        e = assertThrows(InputException.class, () -> Strategies.create("greedy", Params.empty().with("move.repairAftr=3")));
        assertEquals("unknown parameter move.repairAftr for move (known: move.avoidSettled, move.fieldBudget, move.lazyExact, "
                + "move.repairAfter)", e.getMessage());
    }

    @Test
    void typedSettingsMakeTheSameStrategyAsTheirParameters() {
        StrategySettings.Bottleneck b = new StrategySettings.Bottleneck(8, false, true, true);
        assertEquals(b, StrategySettings.Bottleneck.from(b.toParams()));
        assertEquals(new StrategySettings.Bottleneck(15, true, false, true), StrategySettings.Bottleneck.DEFAULTS);
        assertEquals(new StrategySettings.MultiStage(10, 3, 2, 0), StrategySettings.MultiStage.DEFAULTS);
        assertEquals(new StrategySettings.MinCut(0), StrategySettings.MinCut.DEFAULTS);
        assertEquals("bottleneck", Strategies.create(b).name());
        assertEquals("min-cut", Strategies.create(new StrategySettings.MinCut(2)).name());
        assertTrue(Strategies.create(new StrategySettings.MultiStage(4, 3, 2, 1)).reallocates());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new StrategySettings.Bottleneck(0, true, false, true));
        assertEquals("parameter bottleneck.radius=0: must be in 1..100", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new StrategySettings.MultiStage(10, 0, 2, 0));
    }
}
