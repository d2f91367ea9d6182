package org.areaprotection.testing;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.areaprotection.cli.Main;

/** Runs the command line in-process, as {@code java -jar area-protection.jar ARGS} would, and keeps what it printed. */
public final class Cli {
    private Cli() {
    }

    /** What one command printed and returned. */
    public record Outcome(int code, String out, String err) {
        /** The last line on stdout (without its line end), "" if there is none. */
        public String lastLine() {
            String[] lines = out.strip().split("\\R");
            return lines[lines.length - 1];
        }

        /** The lines on stdout. */
        public List<String> outLines() {
            return out.lines().toList();
        }

        /** The lines on stderr (none if it is empty). */
        public List<String> errLines() {
            return err.lines().toList();
        }
    }

    /** Runs {@code Main.run(args)} with stdout and stderr captured as UTF-8. */
    public static Outcome run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Outcome(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    /** {@link #run(String...)} with the arguments as a list. */
    public static Outcome run(List<String> args) {
        return run(args.toArray(String[]::new));
    }
}
