package org.areaprotection.cli;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.areaprotection.Echo;
import org.areaprotection.InputException;

/**
 * Command-line flags of one subcommand: {@code --flag value}, {@code --flag=value}, switches without a
 * value, repeatable flags, and positional arguments. Every flag must be declared, so an unknown or
 * misspelt flag is an {@link InputException} (exit code 2) rather than a silently ignored option.
 *
 * <p>A value is never empty, and a separate value never starts with {@code --}: {@code --plan-out
 * --verbose} is a forgotten value, not a file named {@code --verbose}; such a value must be written
 * {@code --plan-out=--verbose}. Values echoed in messages go through {@link Echo#quote}.
 */
final class Args {
    private final String command;
    private final Map<String, Boolean> declared = new LinkedHashMap<>(); // flag -> takes a value
    private final Map<String, List<String>> values = new HashMap<>();
    private final List<String> positional = new ArrayList<>();

    Args(String command) {
        this.command = command;
        declared.put("--help", false);
    }

    /** Declares a flag that takes a value. */
    Args option(String flag) {
        declared.put(flag, true);
        return this;
    }

    /** Declares a switch without a value. */
    Args flag(String flag) {
        declared.put(flag, false);
        return this;
    }

    Args parse(List<String> args) {
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (a.equals("-h")) {
                a = "--help";
            }
            if (!a.startsWith("--")) {
                positional.add(a);
                continue;
            }
            String flag = a;
            String value = null;
            int eq = a.indexOf('=');
            if (eq > 0) {
                flag = a.substring(0, eq);
                value = a.substring(eq + 1);
            }
            Boolean takesValue = declared.get(flag);
            if (takesValue == null) {
                throw new InputException("unknown flag " + flag + " for '" + command + "' (see: " + command + " --help)");
            }
            if (takesValue) {
                if (value == null) {
                    if (i + 1 >= args.size()) {
                        throw new InputException(flag + " needs a value (see: " + command + " --help)");
                    }
                    value = args.get(++i);
                    if (value.startsWith("--")) {
                        throw new InputException(flag + " needs a value, found the flag " + Echo.quote(value)
                                + " (a value starting with -- is written " + flag + "=VALUE)");
                    }
                }
                if (value.isEmpty()) {
                    throw new InputException(flag + " needs a value, got an empty one");
                }
            } else if (value != null) {
                throw new InputException(flag + " takes no value");
            }
            values.computeIfAbsent(flag, k -> new ArrayList<>()).add(value == null ? "" : value);
        }
        return this;
    }

    boolean has(String flag) {
        return values.containsKey(flag);
    }

    String get(String flag, String def) {
        List<String> v = values.get(flag);
        return v == null ? def : v.get(v.size() - 1);
    }

    String require(String flag) {
        String v = get(flag, null);
        if (v == null) {
            throw new InputException("missing " + flag + " (see: " + command + " --help)");
        }
        return v;
    }

    List<String> all(String flag) {
        return values.getOrDefault(flag, List.of());
    }

    List<String> positional() {
        return positional;
    }

    int getInt(String flag, int def, int min) {
        String v = get(flag, null);
        if (v == null) {
            return def;
        }
        int n;
        try {
            n = Integer.parseInt(v.trim());
        } catch (NumberFormatException e) {
            throw new InputException(flag + " " + Echo.quote(v) + ": not an integer");
        }
        if (n < min) {
            throw new InputException(flag + " " + Echo.quote(v) + ": must be at least " + min);
        }
        return n;
    }

    long getLong(String flag, long def) {
        String v = get(flag, null);
        if (v == null) {
            return def;
        }
        try {
            return Long.parseLong(v.trim());
        } catch (NumberFormatException e) {
            throw new InputException(flag + " " + Echo.quote(v) + ": not an integer");
        }
    }
}
