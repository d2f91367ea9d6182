package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** Defects found in review: counts read after the pooled A* went to another run; the phase limit. */
class MoverDefectsTest {

    private static LraStarMover mover(GridMap map) {
        return new LraStarMover(map, 1, new int[] {map.cell(0, 0), map.cell(9, 4)},
                new int[] {map.cell(9, 2), map.cell(0, 2)}, MoverSettings.DEFAULTS, new SplittableRandom(1));
    }

    @Test
    void countsReadAfterReleaseAreThisRunsEvenWhenTheNextRunSearches() {
        GridMap map = GridMap.fromRows("open", "..........", "..@@@@@@..", "..........", "..@@@@@@..", "..........");
        LraStarMover first = mover(map);
        first.movePhase(Team.ATTACKERS);
        first.movePhase(Team.DEFENDERS);
        long expansions = first.expansions();
        long searches = first.searches();
        assertTrue(expansions > 0 && searches == 2, expansions + " expansions, " + searches + " searches");
        first.release();
        LraStarMover second = mover(map); // takes the pooled A* the first one gave back
        for (int t = 0; t < 5; t++) {
            second.movePhase(Team.ATTACKERS);
            second.movePhase(Team.DEFENDERS);
        }
        assertTrue(second.expansions() > 0);
        assertEquals(expansions, first.expansions(), "the released mover's count must not include the next run's");
        assertEquals(searches, first.searches());
    }

    @Test
    void aMoverRefusesMorePhasesThanItsStampsAllow() {
        GridMap map = GridMap.fromRows("pair", "..");
        LraStarMover mover = new LraStarMover(map, 1, new int[] {0, 1}, new int[] {0, 1}, MoverSettings.DEFAULTS, new SplittableRandom(1));
        for (int p = 0; p < MoverCells.MAX_PHASES; p++) {
            mover.movePhase(p % 2 == 0 ? Team.ATTACKERS : Team.DEFENDERS);
        }
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> mover.movePhase(Team.ATTACKERS));
        assertTrue(e.getMessage().contains("phases"), e.getMessage());
    }
}
