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
        assertEquals(java.util.Set.of("bottleneck.radius", "bottleneck.borderBlocked", "bottleneck.stopAtFirstMiss",
                "bottleneck.rejectFalse"), Strategies.entries().get("bottleneck").parameters());
        assertTrue(Strategies.allParameters().contains("bottleneck.radius"));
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
        assertTrue(e.getMessage().startsWith("unknown parameter bottleneck.raduis for strategy bottleneck (known: "), e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.radius=0")));
        assertEquals("parameter bottleneck.radius=0: must be in 1..100", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.radius=x")));
        assertEquals("parameter bottleneck.radius=x: not an integer", e.getMessage());
        e = assertThrows(InputException.class,
                () -> Strategies.create("bottleneck", Params.empty().with("bottleneck.borderBlocked=yes")));
        assertEquals("parameter bottleneck.borderBlocked=yes: expected true or false", e.getMessage());
        e = assertThrows(InputException.class, () -> Strategies.create("greedy", Params.empty().with("greedy.k=1")));
        assertEquals("unknown parameter greedy.k for strategy greedy (it takes none)", e.getMessage());
        // another strategy's key is not this one's business (run checks the union)
        Strategies.create("greedy", Params.empty().with("bottleneck.radius=3"));
    }
}
