package org.areaprotection.calibration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.areaprotection.InputException;
import org.junit.jupiter.api.Test;

/** The default target (the paper's tables in the jar) and the target format's checks. */
class TargetTableTest {
    @Test
    void thePapersTablesAreTheDefaultTarget() {
        TargetTable paper = TargetTable.paper();
        assertEquals(List.of("RND", "GRD", "SIM"), paper.columns());
        assertEquals(Optional.of(21.6), paper.value("dark-forest", "overlap", "1:1", "RND"));
        assertEquals(Optional.of(14.7), paper.value("ruins", "separated", "1:10", "SIM"));
        assertEquals(Optional.empty(), paper.value("empty", "overlap", "1:1", "RND"));
        assertEquals("bottleneck", TargetTable.strategyOf("SIM"));
        assertEquals("min-cut", TargetTable.strategyOf("min-cut"));
    }

    @Test
    void malformedTargetsNameTheLine() {
        InputException e = assertThrows(InputException.class, () -> TargetTable.parse("t.csv", "map,placement,RND\n"));
        assertTrue(e.getMessage().startsWith("t.csv:1"), e.getMessage());
        e = assertThrows(InputException.class, () -> TargetTable.parse("t.csv", "map,placement,ratio,RND\na,b,1:1,3\na,b,1:1,4\n"));
        assertTrue(e.getMessage().contains("t.csv:3") && e.getMessage().contains("given twice"), e.getMessage());
        e = assertThrows(InputException.class, () -> TargetTable.parse("t.csv", "map,placement,ratio,RND\na,b,1:1,-3\n"));
        assertTrue(e.getMessage().contains("t.csv:2"), e.getMessage());
        assertEquals(Optional.empty(), TargetTable.parse("t.csv", "map,placement,ratio,RND,GRD\na,b,1:1,,4\n").value("a", "b", "1:1", "RND"));
    }
}
