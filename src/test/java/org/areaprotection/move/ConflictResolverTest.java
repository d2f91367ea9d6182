package org.areaprotection.move;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The three rules of docs/model.md §3 on hand-made proposals: trains, swaps, rotations and contested cells. */
class ConflictResolverTest {
    private static final int CELLS = 16;

    /** Agents standing on {@code at}; occupant array of the cells. */
    private static int[] occupants(int... at) {
        int[] occ = new int[CELLS];
        Arrays.fill(occ, -1);
        for (int a = 0; a < at.length; a++) {
            occ[at[a]] = a;
        }
        return occ;
    }

    /** Proposals {@code wants[a]} (-1: agent a does not propose) resolved in one phase; whether each moves. */
    private static boolean[] resolve(int[] at, int[] wants, long seed) {
        ConflictResolver r = new ConflictResolver(at.length, new int[CELLS], 0);
        r.begin();
        for (int a = 0; a < at.length; a++) {
            if (wants[a] >= 0) {
                r.propose(a, wants[a]);
            }
        }
        int kept = r.resolve(new SplittableRandom(seed), occupants(at));
        boolean[] moves = new boolean[at.length];
        for (int i = 0; i < kept; i++) {
            moves[r.kept(i)] = r.moves(r.kept(i));
        }
        return moves;
    }

    @Test
    void aTrainIntoAnEmptyCellMovesAsOne() {
        boolean[] moves = resolve(new int[] {0, 1, 2}, new int[] {1, 2, 3}, 1);
        assertTrue(moves[0] && moves[1] && moves[2]);
    }

    @Test
    void aTrainBehindAnAgentThatStaysDoesNotMove() {
        // agent 2 does not propose (say, the other team's): the cell is neither empty nor being left
        boolean[] moves = resolve(new int[] {0, 1, 2}, new int[] {1, 2, -1}, 1);
        assertFalse(moves[0] || moves[1] || moves[2]);
    }

    @Test
    void aCycleOfTwoIsASwapAndNeitherMoves() {
        boolean[] moves = resolve(new int[] {4, 5}, new int[] {5, 4}, 1);
        assertFalse(moves[0] || moves[1]);
    }

    @Test
    void cyclesOfThreeAndFourRotate() {
        boolean[] three = resolve(new int[] {0, 1, 2}, new int[] {1, 2, 0}, 1);
        assertTrue(three[0] && three[1] && three[2]);
        boolean[] four = resolve(new int[] {0, 1, 5, 4}, new int[] {1, 5, 4, 0}, 1);
        assertTrue(four[0] && four[1] && four[2] && four[3]);
    }

    @Test
    void aContestedCellGoesToExactlyOneClaimantAndBothCanWin() {
        boolean[] won = new boolean[2];
        for (long seed = 1; seed <= 40; seed++) {
            ConflictResolver r = new ConflictResolver(2, new int[CELLS], 0);
            r.begin();
            r.propose(0, 1);
            r.propose(1, 1);
            int kept = r.resolve(new SplittableRandom(seed), occupants(0, 2));
            assertEquals(1, kept);
            assertEquals(1, r.losers());
            int winner = r.kept(0);
            assertTrue(r.moves(winner));
            assertEquals(1 - winner, r.loser(0));
            won[winner] = true;
        }
        assertTrue(won[0] && won[1], "the claim order is drawn, so each claimant wins sometimes");
    }

    @Test
    void aTrainFollowsItsHeadIntoAContestedCellOnlyWhenTheHeadWins() {
        // 0 -> 1 -> 2 is a train whose head (agent 1) contests cell 2 with agent 2 standing at 3
        for (long seed = 1; seed <= 40; seed++) {
            boolean[] moves = resolve(new int[] {0, 1, 3}, new int[] {1, 2, 2}, seed);
            assertEquals(moves[1], moves[0], "seed " + seed + ": the tail moves exactly when the head does");
            assertTrue(moves[1] ^ moves[2], "seed " + seed + ": one claimant enters the cell");
        }
    }

    @Test
    void stampsFromEarlierPhasesNeverCountAsClaims() {
        int[] claim = new int[CELLS];
        ConflictResolver r = new ConflictResolver(1, claim, 0);
        int[] occ = occupants(0);
        for (int phase = 0; phase < 5; phase++) {
            r.begin();
            r.propose(0, 1);
            assertEquals(1, r.resolve(new SplittableRandom(phase), occ), "phase " + phase);
            assertTrue(r.moves(0));
        }
        assertEquals(5, r.phaseStamp());
    }
}
