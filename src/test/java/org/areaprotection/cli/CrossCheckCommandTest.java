package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CrossCheckCommandTest {
    private static final Path SET = Path.of("scenarios/crosscheck");

    /** A user's folder: one of the committed instances and its three prototype rows, one of them altered. */
    private static Path userFolder(Path dir) throws Exception {
        String name = "empty-32-32-overlap-10-s1";
        Files.createDirectories(dir.resolve("instances"));
        Files.copy(SET.resolve("instances").resolve(name + ".txt"), dir.resolve("instances").resolve(name + ".txt"));
        List<String> rows = Files.readAllLines(SET.resolve("prototype-runs.csv"));
        StringBuilder csv = new StringBuilder(rows.get(0)).append('\n');
        for (String r : rows) {
            if (r.startsWith(name + ",RND")) {
                csv.append(r).append('\n');
            } else if (r.startsWith(name + ",GRD")) {
                // one more arrival in the last round than the prototype really had
                String[] f = r.split(",", 6);
                String[] counts = f[5].trim().split(" ");
                int last = Integer.parseInt(counts[counts.length - 1]) + 1;
                counts[counts.length - 1] = String.valueOf(last);
                csv.append(f[0]).append(",GRD,").append(last).append(',').append(f[3]).append(',').append(f[4]).append(',')
                        .append(String.join(" ", counts)).append('\n');
            }
        }
        csv.append(name).append(",SIM,,,,prototype exited\n");
        Files.writeString(dir.resolve("prototype-runs.csv"), csv);
        return dir;
    }

    @Test
    void reportsEqualRowsTheRoundWhereOneDiffersAndTheFailureOfAnother(@TempDir Path tmp) throws Exception {
        Path dir = userFolder(tmp);
        Path out = tmp.resolve("report.md");
        Cli.Outcome o = Cli.run("crosscheck", dir.toString(), "--out", out.toString());
        assertEquals(0, o.code(), o.err());
        assertTrue(o.out().contains("| empty-32-32-overlap-10-s1 | RND | 15 (150) | 15, equal in every round |"), o.out());
        assertTrue(o.out().contains("| empty-32-32-overlap-10-s1 | GRD | 15 (150) | 14, differs from round 150 (15 vs 14) |"), o.out());
        assertTrue(o.out().contains("| empty-32-32-overlap-10-s1 | SIM | failed: prototype exited |"), o.out());
        assertEquals(o.out(), Files.readString(out));
        assertEquals(o.out(), Cli.run("crosscheck", dir.toString()).out(), "the report is the same text on every run");
    }

    @Test
    void aBadFolderOrRowIsOneLineAndExitCodeTwo(@TempDir Path tmp) throws Exception {
        Cli.Outcome missing = Cli.run("crosscheck", tmp.resolve("nowhere").toString());
        assertEquals(2, missing.code());
        assertEquals(1, missing.err().strip().lines().count(), missing.err());
        Path dir = userFolder(tmp);
        Files.writeString(dir.resolve("prototype-runs.csv"), "instance,strategy,arrived,rounds,seconds,arrived_per_round\n"
                + "empty-32-32-overlap-10-s1,XYZ,1,1,1,1\n");
        Cli.Outcome bad = Cli.run("crosscheck", dir.toString());
        assertEquals(2, bad.code());
        assertTrue(bad.err().contains("prototype-runs.csv:2: unknown strategy 'XYZ'"), bad.err());
        assertFalse(bad.err().contains("at org."), bad.err());
    }
}
