package org.areaprotection.scenario;

import org.areaprotection.Echo;
import org.areaprotection.InputException;

/**
 * The paper's team ratio |D|:|A| (defenders to attackers), as written in scenario files and on the
 * command line: {@code 1:1}, {@code 1:2}, {@code 1:10}. With 100 attackers these give 100, 50 and 10
 * defenders.
 *
 * @param defenders the left number, at least 1
 * @param attackers the right number, at least 1
 */
public record Ratio(int defenders, int attackers) {
    public Ratio {
        if (defenders < 1 || attackers < 1) {
            throw new IllegalArgumentException("ratio parts must be positive, got " + defenders + ":" + attackers);
        }
    }

    /**
     * Parses {@code D:A}.
     *
     * @param what names the source in the message, e.g. {@code --ratio}
     * @throws InputException for anything but two positive integers around a colon
     */
    public static Ratio parse(String text, String what) {
        String[] parts = text.trim().split(":", -1);
        if (parts.length == 2) {
            try {
                int d = Integer.parseInt(parts[0].trim());
                int a = Integer.parseInt(parts[1].trim());
                if (d >= 1 && a >= 1) {
                    return new Ratio(d, a);
                }
            } catch (NumberFormatException e) {
                // reported below
            }
        }
        throw new InputException(what + " " + Echo.quote(text) + ": expected defenders:attackers such as 1:2");
    }

    /**
     * The number of defenders for {@code attackerCount} attackers.
     *
     * @throws IllegalArgumentException when the ratio does not give a whole number
     */
    public int defendersFor(int attackerCount) {
        long product = (long) attackerCount * defenders;
        if (product % attackers != 0) {
            throw new IllegalArgumentException("ratio " + this + " gives " + product + "/" + attackers
                    + " defenders for " + attackerCount + " attackers, not a whole number");
        }
        long n = product / attackers;
        if (n > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("ratio " + this + " gives " + n + " defenders for " + attackerCount + " attackers");
        }
        return (int) n;
    }

    /** True when {@link #defendersFor} gives a whole number. */
    public boolean divides(int attackerCount) {
        return ((long) attackerCount * defenders) % attackers == 0;
    }

    @Override
    public String toString() {
        return defenders + ":" + attackers;
    }
}
