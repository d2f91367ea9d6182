package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.areaprotection.experiment.Column;
import org.areaprotection.experiment.ResultsCsv;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code calibrate} on a toy family of three 19 x 12 maps (open, two doors, one door) where the answer is
 * known: a target table made by {@code experiment} from one of them, on the fitting seeds, must select it
 * with gap 0. And bad input: one line, exit code 2, nothing written.
 */
class CalibrateCommandTest {
    private static final String OPEN = map(false, List.of());
    private static final String TWO_DOORS = map(true, List.of(3, 4, 5, 9));
    private static final String ONE_DOOR = map(true, List.of(4));

    /** A 19 x 12 map with an outer wall and, if {@code wall}, a wall down column 9 open at the rows {@code doors}. */
    private static String map(boolean wall, List<Integer> doors) {
        StringBuilder sb = new StringBuilder("type octile\nheight 12\nwidth 19\nmap\n@@@@@@@@@@@@@@@@@@@\n");
        for (int y = 1; y <= 10; y++) {
            char mid = wall && !doors.contains(y) ? '@' : '.';
            sb.append("@........").append(mid).append("........@\n");
        }
        return sb.append("@@@@@@@@@@@@@@@@@@@\n").toString();
    }

    private static final String SCENARIO = """
            name = toy
            attackers = 10
            steps = 25
            seeds = 1..2
            ratios = 1:1 1:2
            strategies = random greedy bottleneck
            placements = overlap
            maps = rooms
            map.rooms.file = %s
            map.rooms.overlap.attackers = 1,1,7,10
            map.rooms.overlap.defenders = 1,1,7,10
            map.rooms.overlap.targets = 11,1,17,10
            """;

    private static Path scenario(Path dir, String mapFile) throws Exception {
        Files.writeString(dir.resolve("open.map"), OPEN);
        Files.writeString(dir.resolve("two-doors.map"), TWO_DOORS);
        Files.writeString(dir.resolve("one-door.map"), ONE_DOOR);
        Path s = dir.resolve("toy-" + mapFile + ".scenario");
        Files.writeString(s, SCENARIO.formatted(mapFile + ".map"));
        return s;
    }

    /** The target CSV of a results file: mean arrivals per cell of random (RND), greedy (GRD), bottleneck (SIM). */
    private static String targets(Path runs) {
        Map<String, double[]> sums = new LinkedHashMap<>();
        for (ResultsCsv.Row r : ResultsCsv.read(runs)) {
            String cell = "rooms," + r.get(Column.PLACEMENT) + "," + r.get(Column.RATIO);
            double[] s = sums.computeIfAbsent(cell, k -> new double[6]);
            int i = List.of("random", "greedy", "bottleneck").indexOf(r.strategy());
            s[2 * i] += r.arrived();
            s[2 * i + 1]++;
        }
        StringBuilder sb = new StringBuilder("map,placement,ratio,RND,GRD,SIM\n");
        for (var e : sums.entrySet()) {
            double[] s = e.getValue();
            sb.append(e.getKey()).append(String.format(Locale.ROOT, ",%.6f,%.6f,%.6f%n", s[0] / s[1], s[2] / s[3], s[4] / s[5]));
        }
        return sb.toString();
    }

    private static Cli.Outcome calibrate(Path scenario, Path out, String... more) {
        List<String> args = new ArrayList<>(List.of("calibrate", scenario.toString(), "--map", "rooms", "--out", out.toString(),
                "--threads", "2"));
        args.addAll(List.of(more));
        return Cli.run(args.toArray(String[]::new));
    }

    private static String chosen(String report) {
        Matcher m = Pattern.compile("(?m)^Chosen: \\*\\*([^*]+)\\*\\*").matcher(report);
        assertTrue(m.find(), report);
        return m.group(1);
    }

    /** The gap on all fitting seeds the ranking gives a candidate. */
    private static String fineGap(String report, String label) {
        Matcher m = Pattern.compile("(?m)^\\| \\d+ \\| " + Pattern.quote(label) + " \\| [0-9.-]+ \\| ([0-9.-]+) \\|").matcher(report);
        assertTrue(m.find(), label + " in\n" + report);
        return m.group(1);
    }

    @Test
    void aTargetMadeFromOneCandidateSelectsIt(@TempDir Path dir) throws Exception {
        assertFalse(OPEN.equals(TWO_DOORS) || TWO_DOORS.equals(ONE_DOOR), "three different maps");
        for (String truth : List.of("two-doors", "one-door")) {
            Path made = dir.resolve("made-" + truth);
            Cli.Outcome e = Cli.run("experiment", scenario(dir, truth).toString(), "--out", made.toString(),
                    "--semantics", "prototype", "--threads", "2");
            assertEquals(0, e.code(), e.err());
            Path target = dir.resolve(truth + ".csv");
            Files.writeString(target, targets(made.resolve("runs.csv")));
            Path out = dir.resolve("cal-" + truth);
            // the scenario's own map is the open one; the family lists the truth between the two others
            Cli.Outcome c = calibrate(scenario(dir, "open"), out, "--target", target.toString(), "--files",
                    dir.resolve("one-door.map") + "," + dir.resolve("two-doors.map") + "," + dir.resolve("open.map"),
                    "--seeds", "1..2", "--coarse", "1", "--test", "3", "--keep", "4");
            assertEquals(0, c.code(), c.err());
            String report = Files.readString(out.resolve("calibration.md"));
            assertEquals(truth, chosen(report), report);
            assertEquals("0.0", fineGap(report, truth), report);
            for (String other : List.of("one-door", "two-doors", "open", "current")) {
                if (!other.equals(truth)) {
                    assertTrue(Double.parseDouble(fineGap(report, other)) > 0, other + " fits as well as " + truth + ":\n" + report);
                }
            }
            assertTrue(c.out().contains("chosen " + truth), c.out());
            assertTrue(report.contains("| prototype | " + truth + " |") && report.contains("| standard | current |"), report);

            // resume plays nothing and writes the same report
            Cli.Outcome again = calibrate(scenario(dir, "open"), out, "--target", target.toString(), "--files",
                    dir.resolve("one-door.map") + "," + dir.resolve("two-doors.map") + "," + dir.resolve("open.map"),
                    "--seeds", "1..2", "--coarse", "1", "--test", "3", "--keep", "4", "--resume");
            assertEquals(0, again.code(), again.err());
            assertTrue(again.out().contains("\n0 runs played"), again.out());
            assertEquals(report, Files.readString(out.resolve("calibration.md")));
        }
    }

    @Test
    void badInputIsOneLineAndExitTwoWithNothingWritten(@TempDir Path dir) throws Exception {
        Path s = scenario(dir, "open");
        Path unknownCell = dir.resolve("unknown.csv");
        Files.writeString(unknownCell, "map,placement,ratio,RND,GRD\nrooms,overlap,1:1,3,4\nrooms,separated,1:1,3,4\n");
        Path noColumn = dir.resolve("nocol.csv");
        Files.writeString(noColumn, "map,placement,ratio,RND\nrooms,overlap,1:1,3\n");
        Path notNumber = dir.resolve("nan.csv");
        Files.writeString(notNumber, "map,placement,ratio,RND,GRD\nrooms,overlap,1:1,3,x\n");
        Path good = dir.resolve("good.csv");
        Files.writeString(good, "map,placement,ratio,RND,GRD,SIM\nrooms,overlap,1:1,3,4,2\nrooms,overlap,1:2,5,6,3\n");
        String files = "--files=" + dir.resolve("two-doors.map");
        Map<String[], String> cases = new LinkedHashMap<>();
        cases.put(new String[] {files, "--target", unknownCell.toString()}, "unknown.csv:3: cell rooms,separated,1:1 is not in scenario toy");
        cases.put(new String[] {files, "--target", noColumn.toString()}, "nocol.csv: no column GRD");
        cases.put(new String[] {files, "--target", dir.resolve("missing.csv").toString()}, "missing.csv: no such file");
        cases.put(new String[] {files, "--target", notNumber.toString()}, "nan.csv:2: GRD 'x' is not a number");
        cases.put(new String[] {"--files", ","}, "--files: the family is empty");
        cases.put(new String[] {}, "give exactly one family");
        cases.put(new String[] {files, "--windows", dir.resolve("open.map").toString()}, "give exactly one family");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--size", "30"}, "--size 30: must be 1..12");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--orientations", "r9"}, "--orientations r9");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--size", "5"}, "no candidate of the family can hold");
        cases.put(new String[] {files, "--size", "5"}, "--size belongs to --windows");
        cases.put(new String[] {"--house", "2,x"}, "--house 2,x: expected door widths");
        cases.put(new String[] {"--house", "9"}, "--house 9: door widths are 1..7");
        cases.put(new String[] {"--house", "3", "--damage", "odd"}, "--damage odd: expected none, ruins or both");
        cases.put(new String[] {files, "--damage", "none"}, "--damage belongs to --house");
        cases.put(new String[] {files, "--rooms", "C"}, "--rooms belongs to --house");
        cases.put(new String[] {"--house", "3", "--rooms", "C,Z"}, "--rooms C,Z: expected distinct rooms among A,B,C,D,E,F,G,H");
        cases.put(new String[] {"--house", "3", "--rooms", "C"}, "--rooms: the map has no separated placement");
        cases.put(new String[] {"--house", "3", "--damage", "holes,holes"}, "--damage holes,holes: expected");
        cases.put(new String[] {files, "--scale", "2"}, "--scale belongs to --windows");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "2,x"}, "--scale x: expected factors such as 4 or 5.12");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "20"}, "--scale 20: must be 1 or more and leave a cell");
        cases.put(new String[] {"--windows", dir.resolve("open.map") + ",", "--size", "5"}, "an empty file name");
        cases.put(new String[] {files, "--free", "25"}, "--free belongs to --windows");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "2", "--free", "25,x"}, "--free 25,x: expected percents");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "2", "--free", "25,25"}, "--free 25,25: percent 25 twice");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "2", "--free", "0"}, "--free 0: must be 1..100");
        cases.put(new String[] {"--windows", dir.resolve("open.map").toString(), "--scale", "1,2", "--free", "25"}, "--free belongs to a --scale above 1");
        cases.put(new String[] {files, "--seeds", "1..3", "--test", "3..4"}, "--seeds and --test share seed 3");
        cases.put(new String[] {files, "--coarse", "9"}, "--coarse 9: more than the 5 fitting seeds");
        cases.put(new String[] {files, "--fit", "RND,XYZ"}, "no column XYZ");
        cases.put(new String[] {files, "--held-out", "RND"}, "--held-out RND is also fitted");
        cases.put(new String[] {files, "--semantics", "odd"}, "--semantics");
        cases.put(new String[] {files, "--bogus"}, "unknown flag --bogus");
        int i = 0;
        for (var e : cases.entrySet()) {
            Path out = dir.resolve("out" + i++);
            List<String> args = new ArrayList<>(List.of("--target", good.toString()));
            args.addAll(List.of(e.getKey()));
            Cli.Outcome o = calibrate(s, out, args.toArray(String[]::new));
            String what = String.join(" ", e.getKey());
            assertEquals(2, o.code(), what + ": " + o.err());
            assertEquals(1, o.err().lines().count(), what + ": " + o.err());
            assertTrue(o.err().contains(e.getValue()), what + ": " + o.err());
            assertFalse(Files.exists(out), what + ": wrote " + out);
        }
        Cli.Outcome wrongMap = Cli.run("calibrate", s.toString(), "--map", "forest", "--out",
                dir.resolve("w").toString(), files, "--target", good.toString());
        assertEquals(2, wrongMap.code());
        assertTrue(wrongMap.err().contains("--map forest: not a map of scenario toy"), wrongMap.err());
        Cli.Outcome help = Cli.run("calibrate", "--help");
        assertEquals(0, help.code());
        assertTrue(help.out().startsWith("usage: calibrate SCENARIO"), help.out());
    }
}
