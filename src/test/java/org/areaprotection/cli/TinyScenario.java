package org.areaprotection.cli;

import java.nio.file.Files;
import java.nio.file.Path;

/** A two-room 11 x 5 map and a scenario of one cell on it (4 attackers, 20 steps), written into a folder. */
final class TinyScenario {
    static final String MAP = "type octile\nheight 5\nwidth 11\nmap\n"
            + "@@@@@@@@@@@\n@.........@\n@....@....@\n@....@....@\n@@@@@@@@@@@\n";

    private TinyScenario() {
    }

    /**
     * The scenario text: line 5 is {@code ratios}, line 13 the first line after the twelve given.
     *
     * @param seeds      the seeds line's value, e.g. {@code 1..4}
     * @param ratios     e.g. {@code 1:1 1:2}
     * @param strategies e.g. {@code random greedy}
     */
    static String text(String seeds, String ratios, String strategies) {
        return """
                name = tiny
                attackers = 4
                steps = 20
                seeds = %s
                ratios = %s
                strategies = %s
                placements = overlap
                maps = rooms
                map.rooms.file = rooms.map
                map.rooms.overlap.attackers = 1,1,4,3
                map.rooms.overlap.defenders = 1,1,4,3
                map.rooms.overlap.targets = 6,1,9,3
                """.formatted(seeds, ratios, strategies);
    }

    /** Writes rooms.map and tiny.scenario with {@code text} into {@code dir}; returns the scenario's path. */
    static Path write(Path dir, String text) throws Exception {
        Files.writeString(dir.resolve("rooms.map"), MAP);
        Path s = dir.resolve("tiny.scenario");
        Files.writeString(s, text);
        return s;
    }
}
