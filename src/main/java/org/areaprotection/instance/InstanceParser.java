package org.areaprotection.instance;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.areaprotection.InputException;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;

/**
 * The reader of {@link InstanceFile}'s text: the format line, the header's key=value lines (each key
 * once, all present, integers in range) and the agent lines, checked against the header's counts and the
 * map's size. Every problem is an {@link InputException} naming the file, line and column. One pass over
 * the lines; the map is opened only once the header is complete.
 */
final class InstanceParser {
    private static final List<String> KEYS = List.of("map_file", "width", "height", "steps", "attackers", "defenders");

    private InstanceParser() {
    }

    /** Where the map comes from: given the map_file value and its place in the file. */
    interface MapSource {
        GridMap get(String ref, int line, int column);
    }

    /**
     * Parses the lines of an instance file named {@code name}, asking {@code maps} for the map its
     * {@code map_file} names.
     *
     * @throws InputException naming {@code name}, line and column of the first problem
     */
    static Instance parse(String name, List<String> lines, MapSource maps) {
        int i = skip(lines, 0);
        if (i >= lines.size()) {
            throw InputException.at(name, 1, 0, "empty file; expected '" + InstanceFile.FORMAT + " " + InstanceFile.VERSION + "'");
        }
        List<Text.Field> head = Text.splitWhitespace(lines.get(i));
        if (head.isEmpty() || !head.get(0).text().equals(InstanceFile.FORMAT)) {
            throw InputException.at(name, i + 1, 1, "expected '" + InstanceFile.FORMAT + " " + InstanceFile.VERSION + "' (or a 2017-prototype file"
                    + " with an 'Agents:' block), found '" + Text.abbreviate(lines.get(i).trim()) + "'");
        }
        if (head.size() != 2 || !head.get(1).text().equals(Integer.toString(InstanceFile.VERSION))) {
            throw InputException.at(name, i + 1, head.get(0).text().length() + 2, "unsupported version '"
                    + (head.size() > 1 ? Text.abbreviate(head.get(1).text()) : "") + "' (this program reads version " + InstanceFile.VERSION + ")");
        }
        // header: key=value lines until the first agent line
        Map<String, String> values = new LinkedHashMap<>();
        Map<String, Integer> keyLine = new LinkedHashMap<>();
        i = skip(lines, i + 1);
        while (i < lines.size() && !isAgentLine(lines.get(i))) {
            String l = lines.get(i);
            int eq = l.indexOf('=');
            String key = eq < 0 ? l.trim() : l.substring(0, eq).trim();
            if (eq < 0 || !KEYS.contains(key)) {
                throw InputException.at(name, i + 1, 1, (eq < 0 ? "expected key=value or an agent line, found '"
                        : "unknown key '") + Text.abbreviate(eq < 0 ? l.trim() : key) + "' (keys: " + String.join(", ", KEYS)
                        + "; agent lines: attacker (x,y) (x,y), defender (x,y))");
            }
            if (values.containsKey(key)) {
                throw InputException.at(name, i + 1, 1, key + " given twice (first on line " + keyLine.get(key) + ")");
            }
            values.put(key, l.substring(eq + 1).trim());
            keyLine.put(key, i + 1);
            i = skip(lines, i + 1);
        }
        for (String k : KEYS) {
            if (!values.containsKey(k)) {
                throw InputException.at(name, (i < lines.size() ? i : endOfText(lines)) + 1, 0, "missing '" + k
                        + "=' before the agent lines");
            }
        }
        int width = headerInt(name, values, keyLine, "width", 1);
        int height = headerInt(name, values, keyLine, "height", 1);
        int steps = headerInt(name, values, keyLine, "steps", 0);
        int attackers = headerInt(name, values, keyLine, "attackers", 0);
        int defenders = headerInt(name, values, keyLine, "defenders", 0);
        int mapLine = keyLine.get("map_file");
        if (values.get("map_file").isEmpty()) {
            throw InputException.at(name, mapLine, 10, "map_file is empty");
        }
        GridMap map = maps.get(values.get("map_file"), mapLine, valueColumn(lines.get(mapLine - 1)));
        if (map.width() != width || map.height() != height) {
            throw InputException.at(name, keyLine.get("width"), 0, "width=" + width + ", height=" + height + ", but map "
                    + map.name() + " is " + map.width() + " x " + map.height());
        }

        InstanceBuilder b = new InstanceBuilder(map).steps(steps);
        for (; i < lines.size(); i = skip(lines, i + 1)) {
            String l = lines.get(i);
            int lineNo = i + 1;
            if (!isAgentLine(l)) {
                throw InputException.at(name, lineNo, 1, "expected an agent line 'attacker (x,y) (x,y)' or 'defender (x,y)', found '"
                        + Text.abbreviate(l.trim()) + "' (the header keys come first)");
            }
            int p = Text.leading(l);
            boolean attacker = l.startsWith("attacker", p);
            p += attacker ? "attacker".length() : "defender".length();
            int[] start = pair(name, lineNo, l, p);
            if (attacker) {
                int[] target = pair(name, lineNo, l, start[3]);
                end(name, lineNo, l, target[3]);
                if (b.attackers() == attackers) {
                    throw InputException.at(name, lineNo, 0, "more attacker lines than attackers=" + attackers
                            + " (line " + keyLine.get("attackers") + ")");
                }
                b.attacker(start[0], start[1], target[0], target[1], name, lineNo, start[2], target[2]);
            } else {
                end(name, lineNo, l, start[3]);
                if (b.defenders() == defenders) {
                    throw InputException.at(name, lineNo, 0, "more defender lines than defenders=" + defenders
                            + " (line " + keyLine.get("defenders") + ")");
                }
                b.defender(start[0], start[1], name, lineNo, start[2]);
            }
        }
        if (b.attackers() < attackers || b.defenders() < defenders) {
            boolean a = b.attackers() < attackers;
            int end = endOfText(lines);
            int have = a ? b.attackers() : b.defenders();
            throw InputException.at(name, end + 1, 0, "the file ends after " + have + (a ? " attacker" : " defender")
                    + (have == 1 ? " line" : " lines") + ", but " + (a ? "attackers=" + attackers : "defenders=" + defenders)
                    + " (line " + keyLine.get(a ? "attackers" : "defenders") + ")");
        }
        return b.build();
    }

    /** The number of lines up to the last non-blank one. */
    private static int endOfText(List<String> lines) {
        int end = lines.size();
        while (end > 0 && lines.get(end - 1).isBlank()) {
            end--;
        }
        return end;
    }

    private static int skip(List<String> lines, int i) {
        while (i < lines.size()) {
            String t = lines.get(i).trim();
            if (!t.isEmpty() && !t.startsWith("#")) {
                break;
            }
            i++;
        }
        return i;
    }

    private static boolean isAgentLine(String l) {
        String t = l.trim();
        return word(t, "attacker") || word(t, "defender");
    }

    private static boolean word(String t, String w) {
        return t.startsWith(w) && (t.length() == w.length() || t.charAt(w.length()) == ' ' || t.charAt(w.length()) == '\t'
                || t.charAt(w.length()) == '(');
    }

    private static int valueColumn(String line) {
        int eq = line.indexOf('=');
        return eq + 2 + Text.leading(line.substring(eq + 1));
    }

    private static int headerInt(String name, Map<String, String> values, Map<String, Integer> keyLine, String key, int min) {
        String v = values.get(key);
        int line = keyLine.get(key);
        int n;
        try {
            n = Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw InputException.at(name, line, 0, key + " '" + Text.abbreviate(v) + "' is not an integer");
        }
        if (n < min) {
            throw InputException.at(name, line, 0, key + " must be at least " + min + ", got " + n);
        }
        return n;
    }

    /**
     * Reads {@code (x,y)} after optional blanks from index {@code p}; returns x, y, the 1-based column of
     * the opening parenthesis and the index after the closing one.
     */
    private static int[] pair(String name, int lineNo, String l, int p) {
        int i = p;
        while (i < l.length() && (l.charAt(i) == ' ' || l.charAt(i) == '\t')) {
            i++;
        }
        if (i >= l.length() || l.charAt(i) != '(') {
            throw InputException.at(name, lineNo, i + 1, "expected a cell (x,y)");
        }
        int close = l.indexOf(')', i);
        if (close < 0) {
            throw InputException.at(name, lineNo, i + 1, "unclosed cell: expected (x,y)");
        }
        String inner = l.substring(i + 1, close);
        int comma = inner.indexOf(',');
        try {
            if (comma < 0) {
                throw new NumberFormatException();
            }
            int x = Integer.parseInt(inner.substring(0, comma).trim());
            int y = Integer.parseInt(inner.substring(comma + 1).trim());
            return new int[] {x, y, i + 1, close + 1};
        } catch (NumberFormatException e) {
            throw InputException.at(name, lineNo, i + 1, "bad cell '" + Text.abbreviate(l.substring(i, close + 1))
                    + "': expected (x,y), two integers");
        }
    }

    private static void end(String name, int lineNo, String l, int p) {
        for (int i = p; i < l.length(); i++) {
            char c = l.charAt(i);
            if (c != ' ' && c != '\t') {
                throw InputException.at(name, lineNo, i + 1, "unexpected '" + Text.abbreviate(l.substring(i).trim())
                        + "' after the agent's cells");
            }
        }
    }
}
