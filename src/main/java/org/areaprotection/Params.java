package org.areaprotection;

import java.util.Collections;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * Named numeric and textual parameters of a run ({@code bottleneck.radius=8}, {@code move.repairAfter=3}).
 * Immutable. Keys are read through typed getters with a default; {@link #requireKnown} rejects keys that
 * no component declared, so that a typo in {@code --param} is an error instead of a silently ignored
 * setting.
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

    public String getString(String key, String def) {
        return values.getOrDefault(key, def);
    }

    public int getInt(String key, int def) {
        String v = values.get(key);
        if (v == null) {
            return def;
        }
        try {
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw new InputException("parameter " + key + "=" + v + ": not an integer");
        }
    }

    public int getInt(String key, int def, int min, int max) {
        int v = getInt(key, def);
        if (v < min || v > max) {
            throw new InputException("parameter " + key + "=" + v + ": must be in " + min + ".." + max);
        }
        return v;
    }

    public long getLong(String key, long def, long min, long max) {
        String v = values.get(key);
        long n;
        if (v == null) {
            n = def;
        } else {
            try {
                n = Long.parseLong(v);
            } catch (NumberFormatException e) {
                throw new InputException("parameter " + key + "=" + v + ": not an integer");
            }
        }
        if (n < min || n > max) {
            throw new InputException("parameter " + key + "=" + n + ": must be in " + min + ".." + max);
        }
        return n;
    }

    public boolean getBoolean(String key, boolean def) {
        String v = values.get(key);
        if (v == null) {
            return def;
        }
        if (v.equalsIgnoreCase("true")) {
            return true;
        }
        if (v.equalsIgnoreCase("false")) {
            return false;
        }
        throw new InputException("parameter " + key + "=" + v + ": expected true or false");
    }

    /** Throws for the first key that is not in {@code known}, listing the known ones. */
    public void requireKnown(Set<String> known) {
        for (String key : values.keySet()) {
            if (!known.contains(key)) {
                throw new InputException("unknown parameter " + key + " (known: " + String.join(", ", new TreeSet<>(known)) + ")");
            }
        }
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
