package org.areaprotection.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.areaprotection.Echo;
import org.areaprotection.InputException;
import org.areaprotection.Version;

/**
 * Entry point of {@code target/area-protection.jar}: dispatches to the subcommands. Bad input of any
 * kind (an {@link InputException}) is printed as one line on stderr with exit code 2; the engine below
 * never sees the command line.
 */
public final class Main {
    static final String PROGRAM = "area-protection";

    private Main() {
    }

    static Map<String, Command> commands() {
        Map<String, Command> m = new LinkedHashMap<>();
        for (Command c : List.<Command>of(
                new PaperCommand(),
                new RunCommand(),
                new ExperimentCommand(),
                new TuneCommand(),
                new MergeCommand(),
                new ReportCommand(),
                new BenchCommand(),
                new CalibrateCommand(),
                new CrossCheckCommand(),
                new ReplayCommand(),
                new RenderCommand())) {
            m.put(c.name(), c);
        }
        return m;
    }

    public static void main(String[] args) {
        int code = run(args, System.out, System.err);
        System.out.flush();
        System.err.flush();
        if (code != 0) {
            System.exit(code);
        }
    }

    /** Runs one command line; returns the exit code. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        Map<String, Command> commands = commands();
        if (args.length == 0 || args[0].equals("--help") || args[0].equals("-h") || args[0].equals("help")) {
            if (args.length > 1 && commands.containsKey(args[1])) {
                out.print(commands.get(args[1]).help());
                return 0;
            }
            out.print(overview(commands));
            return 0;
        }
        if (args[0].equals("--version") || args[0].equals("version")) {
            out.println(PROGRAM + " " + Version.get());
            return 0;
        }
        Command c = commands.get(args[0]);
        if (c == null) {
            String near = nearest(args[0], commands.keySet());
            err.println(PROGRAM + ": unknown command " + Echo.quote(args[0]) + "; "
                    + (near != null ? "did you mean '" + near + "'?" : "commands: " + String.join(", ", commands.keySet())));
            return 2;
        }
        List<String> rest = Arrays.asList(args).subList(1, args.length);
        if (rest.contains("--help") || rest.contains("-h")) {
            out.print(c.help());
            return 0;
        }
        try {
            return c.run(rest, out, err);
        } catch (InputException e) {
            // the message echoes flags and file contents; whatever they hold, it stays one line
            err.println(PROGRAM + " " + c.name() + ": " + Echo.oneLine(e.getMessage()));
            return 2;
        } catch (java.nio.file.InvalidPathException e) { // a flag's file name the file system refuses (a NUL byte)
            err.println(PROGRAM + " " + c.name() + ": " + Echo.quote(e.getInput()) + " is not a usable file name (" + e.getReason() + ")");
            return 2;
        } catch (OutOfMemoryError e) {
            err.println(PROGRAM + " " + c.name() + ": out of memory; give the JVM more with java -Xmx8g -jar ...");
            return 1;
        } catch (Exception e) {
            err.println(PROGRAM + " " + c.name() + ": internal error: " + e);
            e.printStackTrace(err);
            return 1;
        }
    }

    /**
     * The known name closest to {@code typed} by edit distance (insertions, deletions, substitutions and
     * swaps of neighbours count one each), if it is at most 2 and at most half the typed length; else null.
     * Ties go to the name listed first.
     */
    static String nearest(String typed, Iterable<String> names) {
        String best = null;
        int bestDistance = Math.min(2, Math.max(1, typed.length() / 2));
        for (String n : names) {
            int d = editDistance(typed, n);
            if (d <= bestDistance && (best == null || d < editDistance(typed, best))) {
                best = n;
            }
        }
        return best;
    }

    /** Optimal string alignment distance; O(|a| |b|), for the short words of a command line. */
    static int editDistance(String a, String b) {
        int[][] d = new int[a.length() + 1][b.length() + 1];
        for (int i = 0; i <= a.length(); i++) {
            d[i][0] = i;
        }
        for (int j = 0; j <= b.length(); j++) {
            d[0][j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            for (int j = 1; j <= b.length(); j++) {
                int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
                d[i][j] = Math.min(Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1), d[i - 1][j - 1] + cost);
                if (i > 1 && j > 1 && a.charAt(i - 1) == b.charAt(j - 2) && a.charAt(i - 2) == b.charAt(j - 1)) {
                    d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
                }
            }
        }
        return d[a.length()][b.length()];
    }

    static String overview(Map<String, Command> commands) {
        StringBuilder sb = new StringBuilder();
        sb.append("area-protection: simulator for area protection in adversarial multi-agent path finding\n\n");
        sb.append("usage: java -jar target/area-protection.jar COMMAND [FLAGS]\n\ncommands:\n");
        for (Command c : commands.values()) {
            sb.append(String.format("  %-12s %s%n", c.name(), c.summary()));
        }
        sb.append("\nEach command takes --help; --version prints the version. Bad input exits with code 2 and one line on stderr.\n");
        return sb.toString();
    }
}
