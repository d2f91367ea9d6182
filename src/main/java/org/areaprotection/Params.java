package org.areaprotection;

import java.util.Collection;
import java.util.Collections;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * Named parameters of a run as typed ({@code bottleneck.radius=8}, {@code move.repairAfter=3}). Immutable.
 * Values are read through their {@link Parameter} declarations, which own type, default and range;
 * {@link #check} rejects keys that no component declared and bad values, so that a typo in
 * {@code --param} is an error instead of a silently ignored setting.
 */
public final class Params {
    private static final Params EMPTY = new Params(Map.of());
    private final Map<String, String> values;

    private Params(Map<String, String> values) {
        this.values = Collections.unmodifiableMap(new TreeMap<>(values));
    }

    public static Params empty() {
        return EMPTY;
    }

    public static Params of(Map<String, String> values) {
        Objects.requireNonNull(values, "values");
        return values.isEmpty() ? EMPTY : new Params(values);
    }

    /**
     * Parses {@code key=value} as typed on the command line.
     *
     * @throws InputException when the text has no {@code =} or an empty key
     */
    public Params with(String assignment) {
        Objects.requireNonNull(assignment, "assignment");
        int eq = assignment.indexOf('=');
        if (eq <= 0 || eq == assignment.length() - 1) {
            throw new InputException("--param " + assignment + ": expected key=value, e.g. bottleneck.radius=8");
        }
        return with(assignment.substring(0, eq).trim(), assignment.substring(eq + 1).trim());
    }

    public Params with(String key, String value) {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(value, "value");
        Map<String, String> copy = new TreeMap<>(values);
        copy.put(key, value);
        return new Params(copy);
    }

    public Map<String, String> asMap() {
        return values;
    }

    public boolean isEmpty() {
        return values.isEmpty();
    }

    /**
     * Checks every key against the declarations: each must be declared and its value valid, whatever
     * component reads it, so a typo or a bad value for a parameter the run does not use is an error too.
     * A key that was renamed gets a message naming its new key.
     *
     * @throws InputException naming the first unknown key or bad value
     */
    public void check(Collection<Parameter> declared) {
        Map<String, Parameter> byKey = new TreeMap<>();
        for (Parameter d : declared) {
            byKey.put(d.key(), d);
        }
        for (Map.Entry<String, String> e : values.entrySet()) {
            Parameter d = byKey.get(e.getKey());
            if (d == null) {
                throw new InputException(unknown(e.getKey(), declared));
            }
            d.check(e.getValue());
        }
    }

    /** The message for a key no component declares: renamed, or unknown with the known keys. */
    public static String unknown(String key, Collection<Parameter> declared) {
        for (Parameter d : declared) {
            if (key.equals(d.formerKey())) {
                return "parameter " + key + " is now called " + d.key() + " (one key style: owner.camelCase)";
            }
        }
        Set<String> known = new TreeSet<>();
        Set<String> sameOwner = new TreeSet<>();
        int dot = key.indexOf('.');
        for (Parameter d : declared) {
            known.add(d.key());
            if (dot > 0 && d.owner().equals(key.substring(0, dot))) {
                sameOwner.add(d.key());
            }
        }
        return "unknown parameter " + shown(key) + (sameOwner.isEmpty() ? " (known: " + String.join(", ", known) + ")"
                : " for " + key.substring(0, dot) + " (known: " + String.join(", ", sameOwner) + ")");
    }

    /** A key or value echoed in a message: one printable line, cut when long ({@link Echo#shown}). */
    static String shown(String s) {
        return Echo.shown(s);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Params p && p.values.equals(values);
    }

    @Override
    public int hashCode() {
        return values.hashCode();
    }

    @Override
    public String toString() {
        return values.toString();
    }
}
