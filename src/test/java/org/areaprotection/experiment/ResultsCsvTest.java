package org.areaprotection.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Rows are read by column name: other orders, older layouts and a newer version's extra columns. */
class ResultsCsvTest {
    private static final String ROW = "rooms,overlap,1:2,8,4,greedy,3,30,2,17,40,5 9";

    @Test
    void theHeaderIsTheColumnsOfTheRunsTableInOrder() {
        assertEquals("map,placement,ratio,attackers,defenders,strategy,seed,steps,arrived,distance_sum,captured_steps,arrival_steps",
                ResultsCsv.HEADER);
        assertEquals("map,placement,ratio,attackers,defenders,strategy,seed,steps,allocation_ms,simulation_ms", ResultsCsv.TIMINGS_HEADER);
    }

    @Test
    void fieldsAreFoundByNameWhateverTheOrderAndExtraTrailingColumnsAreTolerated(@TempDir Path dir) throws Exception {
        Path plain = dir.resolve("plain.csv");
        Files.writeString(plain, ResultsCsv.HEADER + "\n" + ROW + "\n");
        ResultsCsv.Row want = ResultsCsv.read(plain).get(0);
        assertEquals(2, want.arrived());
        assertEquals("5 9", want.get(Column.ARRIVAL_STEPS));
        assertEquals("rooms,overlap,1:2,8,4,greedy,3,30", want.key());

        Path newer = dir.resolve("newer.csv");
        Files.writeString(newer, ResultsCsv.HEADER + ",peak_mb,note\n" + ROW + ",12,x\n");
        List<ResultsCsv.Row> rows = ResultsCsv.read(newer);
        assertEquals(want.text(), rows.get(0).text());
        assertEquals(List.of("peak_mb", "note"), ResultsCsv.parse(newer, Column.Role.RESULT).unknown());

        Path shuffled = dir.resolve("shuffled.csv");
        Files.writeString(shuffled, "arrival_steps,arrived,map,placement,ratio,attackers,defenders,strategy,seed,steps,distance_sum,captured_steps\n"
                + "5 9,2,rooms,overlap,1:2,8,4,greedy,3,30,17,40\n");
        assertEquals(want.text(), ResultsCsv.read(shuffled).get(0).text());
    }

    @Test
    void aMissingColumnOrABadFieldNamesTheFileLineAndColumn(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("runs.csv");
        Files.writeString(f, ResultsCsv.HEADER.replace(",distance_sum", "") + "\n");
        assertTrue(assertThrows(InputException.class, () -> ResultsCsv.read(f)).getMessage().contains("no column distance_sum"));
        Files.writeString(f, ResultsCsv.HEADER + "\n" + ROW + "\n" + ROW.replace(",3,30,", ",3,-30,") + "\n");
        assertEquals(f + ":3: steps '-30': expected a whole number >= 0",
                assertThrows(InputException.class, () -> ResultsCsv.read(f)).getMessage());
        Files.writeString(f, ResultsCsv.HEADER + "\n" + ROW.replace("1:2", "1:0") + "\n");
        assertTrue(assertThrows(InputException.class, () -> ResultsCsv.read(f)).getMessage().contains("ratio '1:0'"));
    }
}
