package org.areaprotection.move;

import java.util.SplittableRandom;

/**
 * Decides which of one phase's proposed moves happen, by the three rules of docs/model.md §3: a cell is entered
 * only if it is empty or being left; no two agents swap cells; no two agents enter one cell.
 *
 * <p>Contested cells go to the first claimant in an order drawn from the run's generator (a
 * Fisher-Yates shuffle of the proposals in agent order, so the draws are a pure function of the phase).
 * Each claimed cell then has one claimant, so proposals form chains and cycles: a chain ending on an
 * empty cell moves as a train, one ending on an agent that stays does not; a cycle of two is a swap and
 * stays, a longer cycle rotates.
 *
 * <p>Cost O(proposals) per phase: the per-cell claim array (borrowed from the map's pool) and the
 * per-agent marks hold phase stamps that only grow, so nothing is cleared or allocated per phase.
 */
final class ConflictResolver {
    private final int[] claim;     // cell -> phase stamp of its claim
    private final int[] want;      // agent -> proposed cell
    private final int[] proposers;
    private final int[] losers;
    private final int[] keptMark;  // agent -> phase stamp when its proposal survived the claims
    private final int[] visitMark; // agent -> phase stamp when put on a resolution chain
    private final int[] doneMark;  // agent -> phase stamp when its move was decided
    private final int[] chainPos;
    private final boolean[] moves;
    private final int[] chain;
    private int phase;
    private int proposed;
    private int kept;
    private int lost;

    /**
     * @param agents     agents of the run
     * @param claim      per cell, stamps below {@code phaseStamp} (a pooled array is never cleared)
     * @param phaseStamp the last stamp used in {@code claim}
     */
    ConflictResolver(int agents, int[] claim, int phaseStamp) {
        this.claim = claim;
        this.phase = phaseStamp;
        this.want = new int[agents];
        this.proposers = new int[agents];
        this.losers = new int[agents];
        this.keptMark = new int[agents];
        this.visitMark = new int[agents];
        this.doneMark = new int[agents];
        this.chainPos = new int[agents];
        this.moves = new boolean[agents];
        this.chain = new int[agents + 1];
    }

    /** The last stamp written into the claim array (for the next run on the map to start after). */
    int phaseStamp() {
        return phase;
    }

    /** Starts a phase with no proposals. */
    void begin() {
        phase++;
        proposed = 0;
        kept = 0;
        lost = 0;
    }

    /** Agent {@code agent} (at most once per phase) proposes to move into the neighbouring {@code cell}. */
    void propose(int agent, int cell) {
        want[agent] = cell;
        proposers[proposed++] = agent;
    }

    /**
     * Resolves the phase's proposals against where the agents stand now.
     *
     * @param occupant per cell the agent standing there, or a negative value
     * @return the number of proposals that survived the claims ({@link #kept(int)}); the others lost a
     *     contested cell ({@link #loser(int)})
     */
    int resolve(SplittableRandom rng, int[] occupant) {
        for (int i = proposed - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = proposers[i];
            proposers[i] = proposers[j];
            proposers[j] = t;
        }
        for (int i = 0; i < proposed; i++) {
            int a = proposers[i];
            if (claim[want[a]] == phase) {
                losers[lost++] = a;
            } else {
                claim[want[a]] = phase;
                keptMark[a] = phase;
                proposers[kept++] = a;
            }
        }
        for (int i = 0; i < kept; i++) {
            follow(proposers[i], occupant);
        }
        return kept;
    }

    /** The i-th proposal that survived the claims, in claim order. */
    int kept(int i) {
        return proposers[i];
    }

    int losers() {
        return lost;
    }

    /** The i-th agent whose proposal lost its cell to an earlier claimant. */
    int loser(int i) {
        return losers[i];
    }

    /** Whether a kept proposal moves. */
    boolean moves(int agent) {
        return moves[agent];
    }

    /** The cell the agent proposed this phase. */
    int wanted(int agent) {
        return want[agent];
    }

    /**
     * Decides whether {@code start} moves by following the chain of kept proposals whose cells are
     * wanted, marking every agent on it.
     */
    private void follow(int start, int[] occupant) {
        int depth = 0;
        int a = start;
        boolean result;
        while (true) {
            if (doneMark[a] == phase) {
                result = moves[a];
                break;
            }
            if (visitMark[a] == phase) {
                int cycleStart = chainPos[a];
                boolean rotation = depth - cycleStart >= 3;
                for (int i = cycleStart; i < depth; i++) {
                    moves[chain[i]] = rotation;
                    doneMark[chain[i]] = phase;
                }
                depth = cycleStart;
                result = rotation;
                break;
            }
            visitMark[a] = phase;
            chainPos[a] = depth;
            chain[depth++] = a;
            int o = occupant[want[a]];
            if (o < 0) {
                result = true;
                break;
            }
            if (keptMark[o] != phase) {
                result = false; // the occupant stays where it is
                break;
            }
            a = o;
        }
        for (int i = 0; i < depth; i++) {
            moves[chain[i]] = result;
            doneMark[chain[i]] = phase;
        }
    }
}
