package org.areaprotection.cli;

import java.io.PrintStream;
import java.util.Locale;
import java.util.function.IntConsumer;
import java.util.function.LongSupplier;

/**
 * {@code run}'s progress on long runs: after each step, one line on stderr
 * ({@code run: step 40/150, 12 s, about 33 s left}) once the run has taken {@code quietNanos} and then every
 * {@code everyNanos}; a short run prints nothing. Reads the clock once per step and allocates nothing
 * until it prints.
 */
final class StepProgress implements IntConsumer {
    static final long QUIET_NANOS = 3_000_000_000L;
    static final long EVERY_NANOS = 5_000_000_000L;

    private final PrintStream err;
    private final int steps;
    private final LongSupplier clock;
    private final long started;
    private final long quietNanos;
    private final long everyNanos;
    private long nextReport;

    /**
     * @param started the clock's value when the run began (before the allocation)
     * @param clock   nanoseconds, e.g. {@code System::nanoTime}
     */
    StepProgress(PrintStream err, int steps, LongSupplier clock, long started, long quietNanos, long everyNanos) {
        if (quietNanos < 0 || everyNanos <= 0) {
            throw new IllegalArgumentException("quietNanos >= 0 and everyNanos > 0 expected, got " + quietNanos + ", " + everyNanos);
        }
        this.err = err;
        this.steps = steps;
        this.clock = clock;
        this.started = started;
        this.quietNanos = quietNanos;
        this.everyNanos = everyNanos;
        this.nextReport = started + quietNanos;
    }

    /** The progress of {@code run}: quiet for 3 s, then a line every 5 s. */
    static StepProgress of(PrintStream err, int steps) {
        return new StepProgress(err, steps, System::nanoTime, System.nanoTime(), QUIET_NANOS, EVERY_NANOS);
    }

    @Override
    public void accept(int step) {
        long now = clock.getAsLong();
        if (now - nextReport < 0 || step >= steps) {
            return;
        }
        nextReport = now + everyNanos;
        double elapsed = (now - started) / 1e9;
        double left = elapsed / step * (steps - step);
        err.println(String.format(Locale.ROOT, "run: step %d/%d, %.0f s, about %.0f s left", step, steps, elapsed, left));
    }
}
