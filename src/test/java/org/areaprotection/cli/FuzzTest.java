package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.Function;
import org.areaprotection.testing.Cli;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Seeded fuzzing of every parser through the command line (issue 19): valid inputs are mutated
 * (truncated, numbers made huge, negative or NaN, control characters, CRLF line ends, emptied, binary
 * garbage, lines dropped or doubled) and each run must exit 0, or exit 2 with one line on stderr and no
 * stack trace; a failed run must leave no output file behind. Small inputs and 3-step runs keep the
 * whole class to a few seconds.
 */
class FuzzTest {
    /** Mutations per parser; {@code -Dfuzz.rounds=N -Dfuzz.seed=S} for a longer hunt. */
    private static final int ROUNDS = Integer.getInteger("fuzz.rounds", 40);
    private static final long SEED = Long.getLong("fuzz.seed", 0);
    private static final String MAP = HardeningTest.ROOMS;
    private static final String SCEN = "version 1\n0\trooms.map\t11\t5\t1\t1\t7\t2\t6\n0\trooms.map\t11\t5\t2\t1\t8\t3\t6\n"
            + "0\trooms.map\t11\t5\t3\t3\t6\t1\t6\n";
    private static final String SCENARIO = ExperimentCommandTest.SCENARIO;
    private static final String PROTOTYPE = ".....\n.@...\n..G..\nAgents: \n3\n0,0,4,2,0\n1,2,3\n2,1,0,0,1\n";

    private static List<String> workingDirBefore;

    @org.junit.jupiter.api.BeforeAll
    static void rememberWorkingDir() throws IOException {
        workingDirBefore = listing(Path.of(""));
    }

    /** No mutation may make a run write into the working directory (the checkout). */
    @org.junit.jupiter.api.AfterAll
    static void nothingWrittenIntoTheWorkingDir() throws IOException {
        assertEquals(workingDirBefore, listing(Path.of("")));
    }

    private static List<String> listing(Path dir) throws IOException {
        try (var s = Files.list(dir.toAbsolutePath())) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    /** A random mutation of {@code text}; the kinds of damage a hostile or careless user brings. */
    static String mutate(String text, SplittableRandom rng) {
        String[] numbers = {"2147483647", "2147483648", "-1", "-2147483648", "99999999999999999999", "NaN", "0", "1e9", "-0", "+5"};
        String[] junk = {"\u0000", "\u0007", "\u001b[2J", "\r", "\n", "\t", "\u00ff", "\ufffd", "\u202e", ",", "(", ")", "=", ":", " "};
        switch (rng.nextInt(10)) {
            case 0:
                return text.substring(0, rng.nextInt(text.length() + 1)); // truncated
            case 1: { // a number replaced
                List<int[]> runs = new ArrayList<>();
                for (int i = 0; i < text.length(); i++) {
                    if (Character.isDigit(text.charAt(i))) {
                        int j = i;
                        while (j < text.length() && Character.isDigit(text.charAt(j))) {
                            j++;
                        }
                        runs.add(new int[] {i, j});
                        i = j;
                    }
                }
                if (runs.isEmpty()) {
                    return text + numbers[rng.nextInt(numbers.length)];
                }
                int[] r = runs.get(rng.nextInt(runs.size()));
                return text.substring(0, r[0]) + numbers[rng.nextInt(numbers.length)] + text.substring(r[1]);
            }
            case 2: { // control or odd characters inserted
                int at = rng.nextInt(text.length() + 1);
                return text.substring(0, at) + junk[rng.nextInt(junk.length)] + text.substring(at);
            }
            case 3:
                return text.replace("\n", "\r\n");
            case 4:
                return rng.nextBoolean() ? "" : "\n\n";
            case 5: { // binary garbage, alone or appended
                byte[] b = new byte[1 + rng.nextInt(64)];
                rng.nextBytes(b);
                String g = new String(b, StandardCharsets.ISO_8859_1);
                return rng.nextBoolean() ? g : text + g;
            }
            case 6: { // a line dropped
                List<String> lines = new ArrayList<>(Arrays.asList(text.split("\n", -1)));
                lines.remove(rng.nextInt(lines.size()));
                return String.join("\n", lines);
            }
            case 7: { // a line doubled
                List<String> lines = new ArrayList<>(Arrays.asList(text.split("\n", -1)));
                int i = rng.nextInt(lines.size());
                lines.add(i, lines.get(i));
                return String.join("\n", lines);
            }
            case 8: { // one character replaced
                if (text.isEmpty()) {
                    return "x";
                }
                int at = rng.nextInt(text.length());
                return text.substring(0, at) + junk[rng.nextInt(junk.length)] + text.substring(at + 1);
            }
            default: // two mutations
                return mutate(mutate(text, rng), rng);
        }
    }

    /** Exit 0, or exit 2 with one line and no trace and {@code out} as it was before. */
    private static void check(Cli.Outcome o, Path out, List<String> before, String what) throws IOException {
        String context = what + ": exit " + o.code() + ", stderr " + o.err();
        assertTrue(o.code() == 0 || o.code() == 2, context);
        assertFalse(o.err().contains("Exception") || o.err().contains("\tat ") || o.err().contains("internal error"), context);
        if (o.code() == 2) {
            assertEquals(1, o.err().split("\n", -1).length - 1, "one line: " + context);
            assertTrue(o.err().endsWith("\n"), context);
            assertEquals(before, HardeningTest.files(out), "nothing left behind: " + context);
        }
    }

    /** Mutates the file {@code name} in {@code dir} ROUNDS times and runs {@code command} on each. */
    private void fuzz(Path dir, String name, String valid, long seed, Function<Path, String[]> command) throws IOException {
        SplittableRandom rng = new SplittableRandom(SEED * 1000 + seed);
        Path out = Files.createDirectories(dir.resolve("out"));
        Path file = dir.resolve(name);
        Files.writeString(file, valid);
        Cli.Outcome ok = Cli.run(command.apply(out));
        assertEquals(0, ok.code(), "the valid " + name + " runs: " + ok.err());
        clear(out);
        for (int i = 0; i < ROUNDS; i++) {
            String text = mutate(valid, rng);
            Files.write(file, text.getBytes(StandardCharsets.ISO_8859_1));
            List<String> before = HardeningTest.files(out);
            check(Cli.run(command.apply(out)), out, before, name + " round " + i + " " + Arrays.toString(text.getBytes(StandardCharsets.ISO_8859_1)).length() + " bytes: " + escape(text));
            clear(out);
        }
    }

    private static String escape(String s) {
        return org.areaprotection.Echo.escape(s.length() > 300 ? s.substring(0, 300) : s);
    }

    private static void clear(Path out) throws IOException {
        try (var s = Files.walk(out)) {
            for (Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                if (!p.equals(out)) {
                    Files.delete(p);
                }
            }
        }
    }

    private static String[] small(Path map, Path out, String... more) {
        List<String> a = new ArrayList<>(List.of("run", "--map", map.toString(), "--attackers", "2", "--defenders", "2",
                "--attacker-area", "1,1,4,3", "--target-area", "6,1,9,3", "--steps", "3", "--plan-out", out.resolve("p.plan").toString()));
        a.addAll(List.of(more));
        return a.toArray(new String[0]);
    }

    @Test
    void maps(@TempDir Path dir) throws IOException {
        Path map = dir.resolve("rooms.map");
        fuzz(dir, "rooms.map", MAP, 1, out -> small(map, out, "--save-instance", out.resolve("i.inst").toString()));
    }

    @Test
    void scenFiles(@TempDir Path dir) throws IOException {
        Path map = Files.writeString(dir.resolve("rooms.map"), MAP);
        Path scen = dir.resolve("rooms.scen");
        fuzz(dir, "rooms.scen", SCEN, 2, out -> new String[] {"run", "--scen", scen.toString(), "--map", map.toString(),
                "--attackers", "2", "--defenders", "1", "--defender-scen", scen.toString(), "--steps", "3",
                "--plan-out", out.resolve("p.plan").toString()});
    }

    @Test
    void instanceFiles(@TempDir Path dir) throws IOException {
        Path map = Files.writeString(dir.resolve("rooms.map"), MAP);
        Path inst = dir.resolve("i.inst");
        assertEquals(0, Cli.run(small(map, dir, "--save-instance", inst.toString())).code());
        String valid = Files.readString(inst);
        fuzz(dir, "i.inst", valid, 3, out -> new String[] {"run", "--instance", inst.toString(), "--steps", "3",
                "--plan-out", out.resolve("p.plan").toString()});
    }

    @Test
    void prototypeFiles(@TempDir Path dir) throws IOException {
        Path proto = dir.resolve("proto.txt");
        fuzz(dir, "proto.txt", PROTOTYPE, 4, out -> new String[] {"run", "--instance", proto.toString(), "--steps", "3",
                "--plan-out", out.resolve("p.plan").toString()});
    }

    @Test
    void scenarioFiles(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Path scenario = dir.resolve("tiny.scenario");
        // render parses the whole file and runs nothing, so a mutated 'steps' costs no time
        fuzz(dir, "tiny.scenario", SCENARIO, 5, out -> new String[] {"render", "--scenario", scenario.toString(),
                "--png", out.resolve("r.png").toString()});
    }

    @Test
    void planFiles(@TempDir Path dir) throws IOException {
        Path map = Files.writeString(dir.resolve("rooms.map"), MAP);
        assertEquals(0, Cli.run(small(map, dir, "--strategy", "min-cut")).code());
        Path plan = dir.resolve("p.plan");
        String valid = Files.readString(plan);
        fuzz(dir, "p.plan", valid, 6, out -> new String[] {"replay", "--map", map.toString(), "--plan", plan.toString(),
                "--gif", out.resolve("r.gif").toString(), "--png", out.resolve("r.png").toString(), "--at", "2"});
    }

    @Test
    void resultsCsvForMergeAndResume(@TempDir Path dir) throws IOException {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Path scenario = Files.writeString(dir.resolve("tiny.scenario"), SCENARIO);
        Path shard = dir.resolve("shard");
        assertEquals(0, Cli.run("experiment", scenario.toString(), "--out", shard.toString(), "--threads", "1").code());
        String valid = Files.readString(shard.resolve("runs.csv"));
        fuzz(shard, "runs.csv", valid, 7, out -> new String[] {"merge", shard.toString(), "--out", out.toString()});
        Path resumed = dir.resolve("resumed");
        SplittableRandom rng = new SplittableRandom(SEED * 1000 + 8);
        for (int i = 0; i < ROUNDS / 2; i++) {
            Files.createDirectories(resumed);
            String text = mutate(valid, rng);
            Files.write(resumed.resolve("runs.csv"), text.getBytes(StandardCharsets.ISO_8859_1));
            Cli.Outcome o = Cli.run("experiment", scenario.toString(), "--out", resumed.toString(), "--threads", "1", "--resume");
            String context = "resume round " + i + ": exit " + o.code() + ", stderr " + o.err() + " on " + escape(text);
            assertTrue(o.code() == 0 || (o.code() == 2 && o.err().split("\n", -1).length == 2), context);
            assertFalse(o.err().contains("Exception") || o.err().contains("internal error"), context);
            clear(resumed);
        }
    }

    private static final List<String> OUTPUTS = List.of("--plan-out", "--gif", "--png", "--save-instance");

    /**
     * A mutated output name may have become relative, or an output flag may have taken another value:
     * every value of an output flag is put back under {@code out}, so that a run that succeeds writes
     * nothing into the working directory (the checkout). The name itself stays mutated.
     */
    private static void keepOutputsInside(List<String> args, Path out) {
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            int eq = a.indexOf('=');
            String flag = eq > 0 ? a.substring(0, eq) : a;
            if (!OUTPUTS.contains(flag)) {
                continue;
            }
            if (eq > 0) {
                args.set(i, flag + "=" + inside(a.substring(eq + 1), out));
            } else if (i + 1 < args.size()) {
                args.set(i + 1, inside(args.get(i + 1), out));
            }
        }
    }

    private static String inside(String value, Path out) {
        String name = value.replace('/', '_').replace('\\', '_');
        return out + "/" + (name.isEmpty() || name.equals(".") || name.equals("..") ? "x" : name);
    }

    @Test
    void commandLineFlags(@TempDir Path dir) throws IOException {
        Path map = Files.writeString(dir.resolve("rooms.map"), MAP);
        Path out = Files.createDirectories(dir.resolve("out"));
        SplittableRandom rng = new SplittableRandom(SEED * 1000 + 9);
        String[] valid = small(map, out, "--gif", out.resolve("g.gif").toString(), "--gif-every", "2", "--cell-size", "3",
                "--seed", "4", "--strategy", "bottleneck", "--param", "bottleneck.radius=3", "--save-instance", out.resolve("i.inst").toString());
        assertEquals(0, Cli.run(valid).code());
        clear(out);
        for (int i = 0; i < 3 * ROUNDS; i++) {
            List<String> args = new ArrayList<>(Arrays.asList(valid));
            int k = 1 + rng.nextInt(args.size() - 1);
            switch (rng.nextInt(4)) {
                case 0 -> args.remove(k);
                case 1 -> args.add(k, args.get(k));
                case 2 -> args.set(k, mutate(args.get(k), rng));
                default -> args.set(k, args.get(k) + "=" + mutate(args.get(Math.min(k + 1, args.size() - 1)), rng));
            }
            keepOutputsInside(args, out);
            List<String> before = HardeningTest.files(out);
            check(Cli.run(args.toArray(new String[0])), out, before, "flags round " + i + " " + escape(String.join(" ", args)));
            clear(out);
        }
    }
}
