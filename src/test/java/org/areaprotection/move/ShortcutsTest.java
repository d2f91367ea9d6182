package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * The failed-search cache and the component labels answer exactly what a search would: a mover that
 * searches anyway where they say "no path" makes the same moves, phase by phase.
 */
class ShortcutsTest {
    /** Two rooms joined by one-cell doors that agents keep sealing, so searches fail often. */
    private static final String[] ROOMS = {
        "........@........",
        "........@........",
        "...@@...@...@@...",
        "........@........",
        "........@........",
        "@@@@.@@@@@@@.@@@@",
        "........@........",
        "........@........",
        "...@@.......@@...",
        "........@........",
    };

    private static long lastExpansions;

    private static long[] play(GridMap map, int m, int n, long seed, boolean trust, MoverSettings settings, int steps) {
        SplittableRandom draw = new SplittableRandom(seed);
        int agents = m + n;
        int[] free = new int[map.freeCells()];
        for (int c = 0, k = 0; c < map.cells(); c++) {
            if (map.isPassable(c)) {
                free[k++] = c;
            }
        }
        for (int i = free.length - 1; i > 0; i--) {
            int j = draw.nextInt(i + 1);
            int t = free[i];
            free[i] = free[j];
            free[j] = t;
        }
        int[] starts = java.util.Arrays.copyOf(free, agents);
        int[] goals = new int[agents];
        for (int a = 0; a < agents; a++) {
            goals[a] = free[agents + (a % Math.max(1, m))]; // defenders head for attackers' targets: crowded
        }
        LraStarMover mover = new LraStarMover(map, m, starts, goals, settings, new SplittableRandom(seed), trust);
        long[] trace = new long[2 * steps * agents];
        int k = 0;
        for (int t = 0; t < steps; t++) {
            for (Team team : Team.values()) {
                mover.movePhase(team);
                for (int a = 0; a < agents; a++) {
                    if (a < m && mover.cellOf(a) == goals[a]) {
                        mover.freeze(a);
                    }
                    trace[k++] = mover.cellOf(a);
                }
            }
            if (t == steps / 2) {
                for (int a = m; a < agents; a++) {
                    mover.setGoal(a, starts[(a * 7) % agents]); // new goals half way: versions move on
                }
            }
        }
        lastExpansions = mover.expansions();
        mover.release();
        return trace;
    }

    @Test
    void searchingAnywayChangesNoMove() {
        GridMap map = GridMap.fromRows("rooms", ROOMS);
        int compared = 0;
        for (MoverSettings settings : new MoverSettings[] {MoverSettings.DEFAULTS, MoverSettings.DEFAULTS.withAvoidSettled(false),
                MoverSettings.DEFAULTS.withHeuristic(0, false), MoverSettings.DEFAULTS.withHeuristic(0, true)}) {
            for (long seed = 1; seed <= 6; seed++) {
                int m = 10 + (int) seed * 4;
                int n = 8 + (int) seed * 3;
                long[] trusted = play(map, m, n, seed, true, settings, 40);
                long[] checked = play(map, m, n, seed, false, settings, 40);
                assertArrayEquals(checked, trusted, settings + " seed " + seed);
                compared++;
            }
        }
        assertTrue(compared == 24);
    }

    @Test
    void theShortcutsAreTakenInTheseRuns() {
        // the comparison above means something only if the shortcuts spared work: the checking mover
        // expands the nodes of every search they spared
        GridMap map = GridMap.fromRows("rooms", ROOMS);
        long spared = 0;
        for (long seed = 1; seed <= 6; seed++) {
            int m = 10 + (int) seed * 4;
            int n = 8 + (int) seed * 3;
            play(map, m, n, seed, false, MoverSettings.DEFAULTS, 40);
            long checking = lastExpansions;
            play(map, m, n, seed, true, MoverSettings.DEFAULTS, 40);
            spared += checking - lastExpansions;
        }
        assertTrue(spared > 1000, "expansions spared by the shortcuts: " + spared);
    }

    @Test
    void aFailedSearchIsForgottenWhenTheGoalChanges() {
        // the defender's goal is walled in; its search fails and is cached; a new, open goal must be planned
        GridMap map = GridMap.fromRows("pocket", ".....@.", ".....@.", "@@@@@@.");
        int start = map.cell(0, 0);
        LraStarMover mover = new LraStarMover(map, 0, new int[] {start}, new int[] {map.cell(6, 0)}, MoverSettings.DEFAULTS,
                new SplittableRandom(1));
        assertTrue(mover.movePhase(Team.DEFENDERS) == 0);
        mover.setGoal(0, map.cell(4, 1));
        assertTrue(mover.movePhase(Team.DEFENDERS) == 1, "the defender heads for its new goal");
    }
}
