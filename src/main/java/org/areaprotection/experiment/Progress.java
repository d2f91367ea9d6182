package org.areaprotection.experiment;

import java.io.PrintStream;
import java.util.Locale;

/**
 * Progress of a batch on stderr: on a terminal a bar redrawn in place with runs done, runs per second
 * and the estimated time left; otherwise (a log file, CI) a plain line every few seconds. Thread-safe.
 */
public final class Progress {
    private final PrintStream err;
    private final boolean terminal;
    private final int total;
    private final long started = System.nanoTime();
    private final long intervalNanos;
    private long lastPrint;
    private int done;
    private final String label;

    /** A progress display; {@code terminal} chooses the redrawn bar over periodic lines. */
    public Progress(String label, int total, PrintStream err, boolean terminal) {
        this.label = label;
        this.total = total;
        this.err = err;
        this.terminal = terminal;
        this.intervalNanos = terminal ? 200_000_000L : 5_000_000_000L;
    }

    /** A display that prints nothing. */
    public static Progress silent(int total) {
        return new Progress("", total, null, false);
    }

    /** Whether stderr is a terminal, as far as the JDK can tell. */
    public static boolean stderrIsTerminal() {
        return System.console() != null && System.getenv("CI") == null;
    }

    public synchronized void advance() {
        done++;
        long now = System.nanoTime();
        if (err != null && (now - lastPrint >= intervalNanos || done == total)) {
            lastPrint = now;
            print(now);
        }
    }

    public synchronized void finish() {
        if (err != null && terminal) {
            err.println();
        }
    }

    private void print(long now) {
        double secs = (now - started) / 1e9;
        double rate = secs > 0 ? done / secs : 0;
        String eta = rate > 0 ? duration((total - done) / rate) : "?";
        String stats = String.format(Locale.ROOT, "%d/%d runs  %.1f runs/s  ETA %s", done, total, rate, eta);
        if (terminal) {
            int width = 30;
            int filled = total == 0 ? width : (int) ((long) width * done / total);
            err.print("\r" + label + " [" + "#".repeat(filled) + ".".repeat(width - filled) + "] " + stats + "   ");
            err.flush();
        } else {
            err.println(label + " " + stats);
        }
    }

    static String duration(double seconds) {
        long s = Math.round(seconds);
        if (s < 60) {
            return s + "s";
        }
        if (s < 3600) {
            return (s / 60) + "m" + String.format(Locale.ROOT, "%02d", s % 60) + "s";
        }
        return (s / 3600) + "h" + String.format(Locale.ROOT, "%02d", (s % 3600) / 60) + "m";
    }
}
