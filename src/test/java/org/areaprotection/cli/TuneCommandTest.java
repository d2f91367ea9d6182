package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.areaprotection.experiment.Column;
import org.areaprotection.experiment.ResultsCsv;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/**
 * {@code tune} end to end on two rooms joined by two 3-cell doors: 2 cells x 3 training seeds x 5 settings.
 * Expected choices are computed here from the rows of {@code train/runs.csv}, independently of the code
 * under test.
 */
class TuneCommandTest {
    private static final String MAP = "type octile\nheight 12\nwidth 19\nmap\n"
            + "@@@@@@@@@@@@@@@@@@@\n"
            + "@........@........@\n"
            + "@........@........@\n"
            + "@.................@\n"
            + "@.................@\n"
            + "@.................@\n"
            + "@........@........@\n"
            + "@........@........@\n"
            + "@........@........@\n"
            + "@.................@\n"
            + "@........@........@\n"
            + "@@@@@@@@@@@@@@@@@@@\n";
    private static final String SCENARIO = """
            name = two-doors
            attackers = 10
            steps = 25
            seeds = 1..3
            ratios = 1:1 1:2
            strategies = random
            placements = overlap
            maps = rooms
            map.rooms.file = rooms.map
            map.rooms.overlap.attackers = 1,1,7,10
            map.rooms.overlap.defenders = 1,1,7,10
            map.rooms.overlap.targets = 11,1,17,10
            """;
    private static final String DEFAULT = "bottleneck";

    private static Path scenario(Path dir) throws Exception {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Path s = dir.resolve("two-doors.scenario");
        Files.writeString(s, SCENARIO);
        return s;
    }

    private static Outcome tune(Path scenario, Path out, String... more) {
        List<String> args = new ArrayList<>(List.of("tune", scenario.toString(), "--out", out.toString(), "--train", "1..3",
                "--test", "4,5", "--threads", "2"));
        args.addAll(List.of(more));
        return Cli.run(args);
    }

    /** Sum of arrivals per strategy column, in first-seen order, with the run counts. */
    private static Map<String, long[]> sums(Path csv) {
        Map<String, long[]> out = new LinkedHashMap<>();
        for (ResultsCsv.Row r : ResultsCsv.read(csv)) {
            long[] s = out.computeIfAbsent(r.strategy(), k -> new long[2]);
            s[0] += r.arrived();
            s[1]++;
        }
        return out;
    }

    /** The first label of {@code candidates} whose training sum is smallest (all have the same run count). */
    private static String expectedChoice(List<String> candidates, Map<String, long[]> sums) {
        String best = null;
        for (String c : candidates) {
            assertEquals(6, sums.get(c)[1], c + ": 2 cells x 3 seeds");
            if (best == null || sums.get(c)[0] < sums.get(best)[0]) {
                best = c;
            }
        }
        return best;
    }

    private static String chosenIn(String report) {
        Matcher m = Pattern.compile("(?m)^Chosen: `([^`]+)`").matcher(report);
        assertTrue(m.find(), report);
        return m.group(1);
    }

    /** The report without the allocation-time column, the only figures that change between reruns. */
    private static String withoutTimings(String report) {
        return report.replaceAll("(?m)^(\\| \\d+ \\| .*\\| \\d+ \\|) [0-9.]+ \\|$", "$1 _ |");
    }

    /** The report's run-by-run line for chosen against default, counted from a results file. */
    private static String paired(Path csv, String chosen) {
        Map<String, Integer> byDefault = new LinkedHashMap<>();
        Map<String, Integer> byChosen = new LinkedHashMap<>();
        for (ResultsCsv.Row r : ResultsCsv.read(csv)) {
            String run = r.get(Column.MAP) + "," + r.get(Column.PLACEMENT) + "," + r.get(Column.RATIO) + "," + r.get(Column.SEED);
            if (r.strategy().equals(DEFAULT)) {
                byDefault.put(run, r.arrived());
            } else if (r.strategy().equals(chosen)) {
                byChosen.put(run, r.arrived());
            }
        }
        int[] count = new int[3];
        byChosen.forEach((run, a) -> count[Integer.compare(a, byDefault.get(run)) + 1]++);
        return "- run by run (same cell and seed): fewer arrivals in " + count[0] + ", more in " + count[2] + ", as many in " + count[1] + "\n";
    }

    private static String mean(long sum, long n) {
        return String.format(java.util.Locale.ROOT, "%.2f", (double) sum / n);
    }

    @Test
    void choosesTheLowestTrainingMeanFirstInGridOrderAndTestsItAgainstTheDefault(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Path out = dir.resolve("a");
        Outcome o = tune(s, out, "--grid", "move.repairAfter=1,6", "--grid", "bottleneck.borderBlocked=false,true");
        assertEquals(0, o.code(), o.err());
        List<String> candidates = List.of(DEFAULT, "bottleneck[move.repairAfter=1 borderBlocked=false]",
                "bottleneck[move.repairAfter=1 borderBlocked=true]", "bottleneck[move.repairAfter=6 borderBlocked=false]",
                "bottleneck[move.repairAfter=6 borderBlocked=true]");
        Map<String, long[]> train = sums(out.resolve("train/runs.csv"));
        assertEquals(candidates.size(), train.size(), train.keySet().toString());
        String expected = expectedChoice(candidates, train);
        String report = Files.readString(out.resolve("tune.md"));
        assertEquals(expected, chosenIn(report));
        // On this map a grid point beats the default, so both run on the test seeds (the rest of the test needs it).
        assertNotEquals(DEFAULT, expected, report);
        for (String c : candidates) {
            assertTrue(report.contains("`" + c + "`" + (c.equals(DEFAULT) ? " (default)" : "") + (c.equals(expected) ? "**" : "")
                    + " | " + mean(train.get(c)[0], 6) + " | 6 |"), c + " in\n" + report);
        }

        Map<String, long[]> test = sums(out.resolve("test/runs.csv"));
        assertEquals(List.of(DEFAULT, expected).stream().sorted().toList(), test.keySet().stream().sorted().toList());
        assertEquals(4, test.get(DEFAULT)[1]);
        assertEquals(4, test.get(expected)[1]);
        assertTrue(report.contains("| chosen `" + expected + "` | " + mean(train.get(expected)[0], 6) + " | "
                + mean(test.get(expected)[0], 4) + " |"), report);
        assertTrue(report.contains("| default `bottleneck` | " + mean(train.get(DEFAULT)[0], 6) + " | "
                + mean(test.get(DEFAULT)[0], 4) + " |"), report);
        assertTrue(report.contains(paired(out.resolve("test/runs.csv"), expected)), report);
        assertTrue(report.contains(paired(out.resolve("train/runs.csv"), expected)), report);
        assertVerdictFollowsTheInterval(report);
        assertTrue(o.out().contains("best " + expected + " mean " + mean(train.get(expected)[0], 6)), o.out());

        // The same grid with the second axis's values swapped: the same settings, so the same sums, but ties
        // now go to the other order.
        Path swapped = dir.resolve("b");
        assertEquals(0, tune(s, swapped, "--grid", "move.repairAfter=1,6", "--grid", "bottleneck.borderBlocked=true,false").code());
        List<String> swappedOrder = List.of(DEFAULT, candidates.get(2), candidates.get(1), candidates.get(4), candidates.get(3));
        Map<String, long[]> trainSwapped = sums(swapped.resolve("train/runs.csv"));
        for (String c : candidates) {
            assertEquals(train.get(c)[0], trainSwapped.get(c)[0], c);
        }
        assertEquals(expectedChoice(swappedOrder, trainSwapped), chosenIn(Files.readString(swapped.resolve("tune.md"))));
    }

    /** The committed tuning (results/tune, made by the README's command) names no winner within the noise. */
    @Test
    void theCommittedTuningsVerdictFollowsItsInterval() throws Exception {
        String report = Files.readString(org.areaprotection.testing.RepoFiles.root().resolve("results/tune/tune.md"));
        assertVerdictFollowsTheInterval(report);
        // its test difference (-0.03 +- 2.72) lies within the interval: the report must say so in its verdict
        assertTrue(report.contains("not told apart from the default"), report);
    }

    /** A test difference within its 95% interval is reported as such, never as better or worse. */
    private static void assertVerdictFollowsTheInterval(String report) {
        String testSection = report.substring(report.indexOf("## Test"), report.indexOf("Per cell"));
        if (testSection.contains("it includes 0")) {
            assertFalse(testSection.contains("better than the default") || testSection.contains("worse than the default"), testSection);
        } else {
            assertFalse(testSection.contains("not told apart from the default"), testSection);
        }
    }

    @Test
    void aTieWithTheDefaultKeepsTheDefault(@TempDir Path dir) throws Exception {
        // The one grid point is the registry's default setting, so every run ties with the default's.
        Path out = dir.resolve("t");
        Outcome o = tune(scenario(dir), out, "--grid", "bottleneck.radius=15", "--grid", "bottleneck.rejectFalse=true");
        assertEquals(0, o.code(), o.err());
        Map<String, long[]> train = sums(out.resolve("train/runs.csv"));
        assertEquals(train.get(DEFAULT)[0], train.get("bottleneck[radius=15 rejectFalse=true]")[0]);
        String report = Files.readString(out.resolve("tune.md"));
        assertEquals(DEFAULT, chosenIn(report));
        assertEquals(Map.of(DEFAULT, 4L), Map.of(DEFAULT, sums(out.resolve("test/runs.csv")).get(DEFAULT)[1]));
        assertEquals(1, sums(out.resolve("test/runs.csv")).size(), "only the default runs on the test seeds");
        assertTrue(o.out().contains("default kept"), o.out());
    }

    @Test
    void rerunsGiveTheSameReportApartFromTimings(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        String[] grid = {"--grid", "bottleneck.radius=1,3", "--grid", "bottleneck.stopAtFirstMiss=false,true"};
        assertEquals(0, tune(s, dir.resolve("a"), grid).code());
        String first = Files.readString(dir.resolve("a/tune.md"));
        List<String> args = new ArrayList<>(List.of(grid));
        args.addAll(List.of("--threads", "1"));
        assertEquals(0, tune(s, dir.resolve("b"), args.toArray(String[]::new)).code());
        String second = Files.readString(dir.resolve("b/tune.md"));
        assertEquals(withoutTimings(first).replace(dir.resolve("a").toString(), ""), withoutTimings(second).replace(dir.resolve("b").toString(), ""));
        assertNotEquals(first, withoutTimings(first), "the timing column was found and masked");

        // Without --resume an existing folder is not overwritten; with it nothing is played again.
        Outcome again = tune(s, dir.resolve("a"), grid);
        assertEquals(2, again.code());
        assertTrue(again.err().contains("exists: add --resume"), again.err());
        List<String> resume = new ArrayList<>(List.of(grid));
        resume.add("--resume");
        Outcome resumed = tune(s, dir.resolve("a"), resume.toArray(String[]::new));
        assertEquals(0, resumed.code(), resumed.err());
        assertTrue(resumed.out().contains("30 runs (0 new)"), resumed.out());
        assertEquals(first, Files.readString(dir.resolve("a/tune.md")));

        // Resuming with another grid: the rows of the old grid stay in the files but do not count.
        String[] other = {"--grid", "bottleneck.radius=3,1"};
        assertEquals(0, tune(s, dir.resolve("c"), other).code());
        List<String> otherResume = new ArrayList<>(List.of(other));
        otherResume.add("--resume");
        assertEquals(0, tune(s, dir.resolve("a"), otherResume.toArray(String[]::new)).code());
        assertTrue(sums(dir.resolve("a/train/runs.csv")).containsKey("bottleneck[radius=1 stopAtFirstMiss=true]"));
        assertEquals(withoutTimings(Files.readString(dir.resolve("c/tune.md"))).replace(dir.resolve("c").toString(), ""),
                withoutTimings(Files.readString(dir.resolve("a/tune.md"))).replace(dir.resolve("a").toString(), ""));
    }

    @Test
    void badInputIsOneLineAndExitTwoBeforeAnyRun(@TempDir Path dir) throws Exception {
        Path s = scenario(dir);
        Map<List<String>, String> cases = new LinkedHashMap<>();
        cases.put(List.of("--grid", "bottleneck.size=1,2"), "grid key bottleneck.size is not a parameter of bottleneck");
        cases.put(List.of("--grid", "bottleneck.radius"), "--grid bottleneck.radius: expected KEY=V1,V2,...");
        cases.put(List.of("--grid", "bottleneck.radius="), "--grid bottleneck.radius=: expected KEY=V1,V2,...");
        cases.put(List.of("--grid", "bottleneck.radius=4,,8"), "--grid bottleneck.radius=4,,8: empty value in the list");
        cases.put(List.of("--grid", "bottleneck.radius=4,4"), "grid bottleneck.radius: value 4 listed twice");
        cases.put(List.of("--grid", "bottleneck.radius=4", "--grid", "bottleneck.radius=8"), "grid key bottleneck.radius given twice");
        cases.put(List.of("--grid", "bottleneck.radius=4,x"), "parameter bottleneck.radius=x: not an integer");
        cases.put(List.of("--grid", "bottleneck.radius=4,500"), "parameter bottleneck.radius=500: must be in 1..100");
        cases.put(List.of("--train", "1..5", "--test", "4..8"), "--train and --test overlap in seeds 4, 5");
        cases.put(List.of("--train", ""), "--train needs a value, got an empty one");
        cases.put(List.of("--test", "6..3"), "--test 6..3: range 6..3 is empty");
        cases.put(List.of("--strategy", "nope"), "unknown strategy 'nope'");
        cases.put(List.of("--strategy", "greedy"), "no default grid for strategy greedy");
        cases.put(List.of("--strategy", "random", "--grid", "bottleneck.radius=4,8"), "grid key bottleneck.radius is not a parameter of random");
        int i = 0;
        for (Map.Entry<List<String>, String> c : cases.entrySet()) {
            Path out = dir.resolve("bad" + i++);
            List<String> args = new ArrayList<>(List.of("tune", s.toString(), "--out", out.toString()));
            args.addAll(c.getKey());
            Outcome o = Cli.run(args.toArray(String[]::new));
            assertEquals(2, o.code(), c.getKey() + ": " + o.err());
            assertEquals(1, o.err().strip().lines().count(), o.err());
            assertTrue(o.err().startsWith("area-protection tune: " + c.getValue()), c.getKey() + ": " + o.err());
            assertFalse(Files.exists(out), c.getKey() + ": nothing is written for bad input");
        }
        assertEquals(2, Cli.run("tune", "--out", dir.resolve("x").toString()).code());
        assertEquals(2, Cli.run("tune", dir.resolve("none.scenario").toString(), "--out", dir.resolve("x").toString()).code());
    }
}
