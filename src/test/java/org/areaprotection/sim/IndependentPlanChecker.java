package org.areaprotection.sim;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A checker of docs/model.md §7 plan files written from the spec alone, sharing no code with the library: it reads
 * the text, the map's passability given as rows, and checks the header, the line count and order, and the
 * rules of docs/model.md §3. Returns the problems found; empty means the plan is valid.
 */
public final class IndependentPlanChecker {
    private static final Pattern PAIR = Pattern.compile("\\((-?\\d+),(-?\\d+)\\)");

    private IndependentPlanChecker() {
    }

    public static List<String> check(String plan, String[] mapRows) {
        List<String> problems = new ArrayList<>();
        String[] lines = plan.split("\n");
        Map<String, String> header = new HashMap<>();
        int i = 0;
        for (; i < lines.length && !lines[i].equals("solution="); i++) {
            int eq = lines[i].indexOf('=');
            header.put(lines[i].substring(0, eq), lines[i].substring(eq + 1));
        }
        for (String key : List.of("map_file", "agents", "attackers", "defenders", "steps", "starts", "goals")) {
            if (!header.containsKey(key)) {
                problems.add("missing " + key);
            }
        }
        if (!problems.isEmpty()) {
            return problems;
        }
        int agents = Integer.parseInt(header.get("agents"));
        int m = Integer.parseInt(header.get("attackers"));
        int steps = Integer.parseInt(header.get("steps"));
        if (m + Integer.parseInt(header.get("defenders")) != agents) {
            problems.add("team sizes do not add up");
        }
        List<int[]> starts = pairs(header.get("starts"));
        List<int[]> goals = pairs(header.get("goals"));
        if (starts.size() != agents || goals.size() != agents) {
            problems.add("starts/goals do not list every agent");
            return problems;
        }
        List<List<int[]>> frames = new ArrayList<>();
        for (int k = i + 1; k < lines.length; k++) {
            String line = lines[k];
            String prefix = (k - i - 1) + ":";
            if (!line.startsWith(prefix)) {
                problems.add("line " + (k + 1) + " is not numbered " + (k - i - 1));
                return problems;
            }
            if (!line.endsWith("),")) {
                problems.add("line " + (k + 1) + " does not end with a comma after the last pair");
            }
            List<int[]> f = pairs(line.substring(prefix.length()));
            if (f.size() != agents) {
                problems.add("line " + (k + 1) + " has " + f.size() + " pairs");
                return problems;
            }
            frames.add(f);
        }
        if (frames.size() != 2 * steps + 1) {
            problems.add(frames.size() + " frames for " + steps + " steps");
            return problems;
        }
        for (int a = 0; a < agents; a++) {
            if (!same(frames.get(0).get(a), starts.get(a))) {
                problems.add("frame 0 differs from starts for agent " + a);
            }
        }
        for (int f = 0; f < frames.size(); f++) {
            Set<String> used = new HashSet<>();
            for (int[] p : frames.get(f)) {
                if (p[1] < 0 || p[1] >= mapRows.length || p[0] < 0 || p[0] >= mapRows[0].length()
                        || ".GS".indexOf(mapRows[p[1]].charAt(p[0])) < 0) {
                    problems.add("frame " + f + ": agent on a blocked or off-map cell " + p[0] + "," + p[1]);
                }
                if (!used.add(p[0] + "," + p[1])) {
                    problems.add("frame " + f + ": two agents on " + p[0] + "," + p[1]);
                }
            }
            if (f == 0) {
                continue;
            }
            boolean attackersPhase = f % 2 == 1;
            List<int[]> prev = frames.get(f - 1);
            List<int[]> next = frames.get(f);
            for (int a = 0; a < agents; a++) {
                int[] p = prev.get(a);
                int[] q = next.get(a);
                if (same(p, q)) {
                    continue;
                }
                if (Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) != 1) {
                    problems.add("frame " + f + ": agent " + a + " moved more than one cell");
                }
                if ((a < m) != attackersPhase) {
                    problems.add("frame " + f + ": agent " + a + " moved out of its phase");
                }
                if (a < m && f >= 2 && same(p, goals.get(a))) {
                    problems.add("frame " + f + ": attacker " + a + " left its target");
                }
                for (int b = 0; b < agents; b++) {
                    if (b != a && same(prev.get(b), q) && same(next.get(b), p)) {
                        problems.add("frame " + f + ": agents " + a + " and " + b + " swapped");
                    }
                }
            }
        }
        return problems;
    }

    /** The number of attackers on their targets in the last line. */
    public static int arrivedInLastLine(String plan) {
        String[] lines = plan.split("\n");
        Map<String, String> header = new HashMap<>();
        for (String l : lines) {
            int eq = l.indexOf('=');
            if (eq > 0 && !l.contains(":")) {
                header.put(l.substring(0, eq), l.substring(eq + 1));
            }
        }
        int m = Integer.parseInt(header.get("attackers"));
        List<int[]> goals = pairs(header.get("goals"));
        String last = lines[lines.length - 1];
        List<int[]> f = pairs(last.substring(last.indexOf(':') + 1));
        int n = 0;
        for (int a = 0; a < m; a++) {
            if (same(f.get(a), goals.get(a))) {
                n++;
            }
        }
        return n;
    }

    private static boolean same(int[] p, int[] q) {
        return p[0] == q[0] && p[1] == q[1];
    }

    private static List<int[]> pairs(String text) {
        List<int[]> out = new ArrayList<>();
        Matcher mt = PAIR.matcher(text);
        while (mt.find()) {
            out.add(new int[] {Integer.parseInt(mt.group(1)), Integer.parseInt(mt.group(2))});
        }
        return out;
    }
}
