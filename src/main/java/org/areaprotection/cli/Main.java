package org.areaprotection.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.areaprotection.InputException;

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
        Command c = commands.get(args[0]);
        if (c == null) {
            err.println(PROGRAM + ": unknown command '" + args[0] + "' (commands: " + String.join(", ", commands.keySet()) + ")");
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
            err.println(PROGRAM + " " + c.name() + ": " + e.getMessage());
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

    static String overview(Map<String, Command> commands) {
        StringBuilder sb = new StringBuilder();
        sb.append("area-protection: simulator for area protection in adversarial multi-agent path finding\n\n");
        sb.append("usage: java -jar target/area-protection.jar COMMAND [FLAGS]\n\ncommands:\n");
        for (Command c : commands.values()) {
            sb.append(String.format("  %-12s %s%n", c.name(), c.summary()));
        }
        sb.append("\nEach command takes --help. Bad input exits with code 2 and one line on stderr.\n");
        return sb.toString();
    }
}
