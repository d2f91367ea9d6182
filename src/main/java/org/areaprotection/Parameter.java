package org.areaprotection;

import java.util.Objects;

/**
 * The declaration of one run parameter: its key ({@code owner.name}, the name in camelCase), type,
 * default, range and a one-line help. Each owner (the mover, each strategy) declares its parameters once;
 * the typed settings records read them through {@link #intValue}, {@link #longValue} and
 * {@link #booleanValue}, and the command line, the scenario parser, {@code tune} and the README's tables
 * are checked against them. Immutable.
 */
public final class Parameter {
    /** The kinds of values. */
    public enum Type { INTEGER, BOOLEAN }

    private final String key;
    private final Type type;
    private final long defaultValue;
    private final long min;
    private final long max;
    private final String help;
    private final String formerKey;

    private Parameter(String key, Type type, long defaultValue, long min, long max, String help, String formerKey) {
        this.key = Objects.requireNonNull(key, "key");
        this.type = type;
        this.defaultValue = defaultValue;
        this.min = min;
        this.max = max;
        this.help = Objects.requireNonNull(help, "help");
        this.formerKey = formerKey;
        if (!key.matches("[a-z][a-z-]*\\.[a-z][A-Za-z0-9]*")) {
            throw new IllegalArgumentException("parameter key must be owner.camelCase, got " + key);
        }
        if (min > max || defaultValue < min || defaultValue > max) {
            throw new IllegalArgumentException(key + ": default " + defaultValue + " outside " + min + ".." + max);
        }
    }

    /** A whole-number parameter with an inclusive range. */
    public static Parameter integer(String key, long defaultValue, long min, long max, String help) {
        return new Parameter(key, Type.INTEGER, defaultValue, min, max, help, null);
    }

    /** A {@code true}/{@code false} parameter. */
    public static Parameter bool(String key, boolean defaultValue, String help) {
        return new Parameter(key, Type.BOOLEAN, defaultValue ? 1 : 0, 0, 1, help, null);
    }

    /** The same declaration, noting the key it had before, so that an old file gets a clear message. */
    public Parameter formerly(String oldKey) {
        return new Parameter(key, type, defaultValue, min, max, help, Objects.requireNonNull(oldKey, "oldKey"));
    }

    public String key() {
        return key;
    }

    /** The part of the key before the dot: the mover ({@code move}) or a strategy's name. */
    public String owner() {
        return key.substring(0, key.indexOf('.'));
    }

    public Type type() {
        return type;
    }

    /** The key this parameter had in earlier versions, or null. */
    public String formerKey() {
        return formerKey;
    }

    public String help() {
        return help;
    }

    /** The default as typed: {@code 15}, {@code true}. */
    public String defaultText() {
        return type == Type.BOOLEAN ? Boolean.toString(defaultValue == 1) : Long.toString(defaultValue);
    }

    /** The values allowed: {@code true or false}, {@code 1..100}, {@code >= 0}. */
    public String rangeText() {
        if (type == Type.BOOLEAN) {
            return "true or false";
        }
        if (max == Long.MAX_VALUE || max == Integer.MAX_VALUE) {
            return ">= " + min;
        }
        return min + ".." + max;
    }

    /**
     * Checks a value as typed.
     *
     * @throws InputException {@code parameter KEY=VALUE: ...} when it is not of the type or out of range
     */
    public void check(String value) {
        parse(value);
    }

    private long parse(String value) {
        Objects.requireNonNull(value, "value");
        if (type == Type.BOOLEAN) {
            if (value.equalsIgnoreCase("true")) {
                return 1;
            }
            if (value.equalsIgnoreCase("false")) {
                return 0;
            }
            throw new InputException("parameter " + key + "=" + Params.shown(value) + ": expected true or false");
        }
        long n;
        try {
            n = Long.parseLong(value);
        } catch (NumberFormatException e) {
            throw new InputException("parameter " + key + "=" + Params.shown(value) + ": not an integer");
        }
        if (n < min || n > max) {
            throw new InputException("parameter " + key + "=" + n + ": must be " + (rangeText().startsWith(">=") ? "" : "in ") + rangeText());
        }
        return n;
    }

    private long value(Params p) {
        String v = p.asMap().get(key);
        return v == null ? defaultValue : parse(v);
    }

    /** The value in {@code p}, or the default. @throws InputException for a bad value */
    public int intValue(Params p) {
        if (type != Type.INTEGER || min < Integer.MIN_VALUE || max > Integer.MAX_VALUE) {
            throw new IllegalStateException(key + " is not an int parameter");
        }
        return (int) value(p);
    }

    /** The value in {@code p}, or the default. @throws InputException for a bad value */
    public long longValue(Params p) {
        if (type != Type.INTEGER) {
            throw new IllegalStateException(key + " is not an integer parameter");
        }
        return value(p);
    }

    /** The value in {@code p}, or the default. @throws InputException for a bad value */
    public boolean booleanValue(Params p) {
        if (type != Type.BOOLEAN) {
            throw new IllegalStateException(key + " is not a boolean parameter");
        }
        return value(p) == 1;
    }

    /** The row of the README's parameter tables: {@code | `key` | `default` | range | help |}. */
    public String markdownRow() {
        return "| `" + key + "` | `" + defaultText() + "` | " + rangeText() + " | " + help + " |";
    }

    @Override
    public String toString() {
        return key + " (" + rangeText() + ", default " + defaultText() + ")";
    }

}
