package org.areaprotection.scenario;

import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;
import org.areaprotection.InputException;

/**
 * The scenario file's line format and the syntax of its values: {@code key = value} lines (each key
 * once), {@code #} comments and blank lines; values as words, positive integers, integer lists with
 * ranges, names and vectors. What the keys mean is {@link ScenarioParser}'s business. Every problem is
 * an {@link InputException} naming the source, the line and the column.
 */
final class ScenarioLines {
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9_-]+");
    /** Upper bound on the seeds or distances one line may expand to. */
    private static final int MAX_LIST = 1_000_000;

    /** One {@code key = value} line. */
    record Line(int number, String key, String value, int valueColumn) {
    }

    /** A word of a value with its column. */
    record Token(String text, int column) {
    }

    private final String source;
    private final Map<String, Line> lines = new LinkedHashMap<>();

    /** Reads the lines of {@code text}, named {@code source} in messages. */
    ScenarioLines(String source, String text) {
        this.source = source;
        read(text.lines().toList());
    }

    /** The line of {@code key}, or null. */
    Line get(String key) {
        return lines.get(key);
    }

    /** Every line, in file order. */
    Collection<Line> values() {
        return lines.values();
    }

    private void read(List<String> rawLines) {
        for (int i = 0; i < rawLines.size(); i++) {
            String raw = rawLines.get(i);
            String trimmed = raw.strip();
            if (trimmed.isEmpty() || trimmed.startsWith("#")) {
                continue;
            }
            int n = i + 1;
            int eq = raw.indexOf('=');
            if (eq < 0) {
                throw InputException.at(source, n, 1, "expected 'key = value', found '" + trimmed + "'");
            }
            String key = raw.substring(0, eq).strip();
            if (key.isEmpty()) {
                throw InputException.at(source, n, 1, "missing key before '='");
            }
            String after = raw.substring(eq + 1);
            int lead = 0;
            while (lead < after.length() && Character.isWhitespace(after.charAt(lead))) {
                lead++;
            }
            String value = after.strip();
            Line previous = lines.get(key);
            if (previous != null) {
                throw InputException.at(source, n, 1, "duplicate key '" + key + "' (first at line " + previous.number() + ")");
            }
            lines.put(key, new Line(n, key, value, eq + 2 + lead));
        }
    }

    Line require(String key) {
        Line l = lines.get(key);
        if (l == null) {
            throw InputException.at(source, 0, 0, "missing line '" + key + " = ...'");
        }
        return l;
    }

    List<String> names(Line l, String what) {
        List<String> out = new ArrayList<>();
        for (Token t : tokens(l)) {
            if (!NAME.matcher(t.text()).matches()) {
                throw at(l, t.column(), "'" + t.text() + "' is not a " + what + " name (letters, digits, '-' and '_')");
            }
            if (out.contains(t.text())) {
                throw at(l, t.column(), what + " '" + t.text() + "' listed twice");
            }
            out.add(t.text());
        }
        return out;
    }

    List<Token> tokens(Line l) {
        List<Token> out = new ArrayList<>();
        String v = l.value();
        int i = 0;
        while (i < v.length()) {
            while (i < v.length() && Character.isWhitespace(v.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < v.length() && !Character.isWhitespace(v.charAt(i))) {
                i++;
            }
            if (i > start) {
                out.add(new Token(v.substring(start, i), l.valueColumn() + start));
            }
        }
        if (out.isEmpty()) {
            throw at(l, l.valueColumn(), "'" + l.key() + "' needs a value");
        }
        return out;
    }

    int positiveInt(Line l) {
        List<Token> ts = tokens(l);
        if (ts.size() != 1) {
            throw at(l, ts.get(1).column(), "'" + l.key() + "' takes one number");
        }
        long v = number(l, ts.get(0).text(), ts.get(0).column());
        if (v < 1 || v > Integer.MAX_VALUE) {
            throw at(l, ts.get(0).column(), l.key() + " must be a positive integer, got " + ts.get(0).text());
        }
        return (int) v;
    }

    long number(Line l, String text, int column) {
        try {
            return Long.parseLong(text);
        } catch (NumberFormatException e) {
            throw at(l, column, "'" + text + "' is not an integer");
        }
    }

    /** Integers and ranges {@code a..b} or {@code a..b/step}, in order, no repeats, each at least {@code min}. */
    long[] longList(Line l, long min) {
        List<Long> out = new ArrayList<>();
        Set<Long> seen = new HashSet<>();
        for (Token t : tokens(l)) {
            String s = t.text();
            int dots = s.indexOf("..");
            long from;
            long to;
            long step = 1;
            if (dots < 0) {
                from = number(l, s, t.column());
                to = from;
            } else {
                from = number(l, s.substring(0, dots), t.column());
                String rest = s.substring(dots + 2);
                int slash = rest.indexOf('/');
                if (slash >= 0) {
                    step = number(l, rest.substring(slash + 1), t.column() + dots + 3 + slash);
                    rest = rest.substring(0, slash);
                }
                to = number(l, rest, t.column() + dots + 2);
                if (to < from || step < 1) {
                    throw at(l, t.column(), "range '" + s + "': expected a..b or a..b/step with a <= b and step >= 1");
                }
            }
            for (long v = from; v <= to; v += step) {
                if (v < min) {
                    throw at(l, t.column(), l.key() + " must not be below " + min + ", got " + v);
                }
                if (!seen.add(v)) {
                    throw at(l, t.column(), "value " + v + " listed twice");
                }
                out.add(v);
                if (out.size() > MAX_LIST) {
                    throw at(l, t.column(), "more than " + MAX_LIST + " values");
                }
                if (v > Long.MAX_VALUE - step) {
                    break;
                }
            }
        }
        return out.stream().mapToLong(Long::longValue).toArray();
    }

    int[] vector(Line l) {
        String[] parts = l.value().split(",", -1);
        if (parts.length != 2) {
            throw at(l, l.valueColumn(), "expected dx,dy (cells moved per unit of distance), e.g. 1,0");
        }
        int[] v = new int[2];
        int col = l.valueColumn();
        for (int i = 0; i < 2; i++) {
            long n = number(l, parts[i].strip(), col);
            if (Math.abs(n) > 1000) {
                throw at(l, col, "vector component " + n + " is too large");
            }
            v[i] = (int) n;
            col += parts[i].length() + 1;
        }
        return v;
    }

    /** The scenario's key = value lines, sorted, one per line: what it defines, comments and order aside. */
    String settingsText() {
        StringBuilder sb = new StringBuilder();
        new TreeSet<>(lines.keySet()).forEach(k -> sb.append(k).append('=').append(lines.get(k).value()).append('\n'));
        return sb.toString();
    }

    String where(Line l) {
        return source + ":" + l.number();
    }

    InputException at(Line l, int column, String message) {
        return InputException.at(source, l.number(), column, message);
    }
}
