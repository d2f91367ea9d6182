package org.areaprotection.attack;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/**
 * When {@code reassign} re-matches: the steps of its re-matchings under a scripted run of standstills
 * (the view's stuck counts set by hand, step by step), for the cadence alone, the early trigger on a
 * count of newly blocked attackers, with and without restarting the cadence; and that a re-matching
 * whose inputs are the last one's is not redone but gives the same orders.
 */
class ReassignTriggerTest {
    private static final GridMap MAP = GridMap.fromRows("line", "..........", "..........");

    /**
     * Five attackers (the last arrived), stuck counts per step 1..16: attacker 0 becomes blocked (2 still
     * phases) at step 2, attacker 1 at step 3, attackers 2 and 3 at step 9; the arrived attacker 4 shows
     * 2 at step 5, which must not count.
     */
    private static List<Integer> matchSteps(int every, int blockedCount, int minGap, boolean restart) {
        int m = 5;
        int[] targets = {MAP.cell(9, 0), MAP.cell(9, 1), MAP.cell(8, 0), MAP.cell(8, 1), MAP.cell(0, 1)};
        int[] cells = {MAP.cell(1, 0), MAP.cell(2, 0), MAP.cell(3, 0), MAP.cell(4, 0), MAP.cell(0, 1), MAP.cell(5, 1)};
        int[] assigned = targets.clone();
        int[] stuck = new int[m];
        int[] clock = {1};
        int[] arrival = {0, 0, 0, 0, 1};
        AttackerView view = new AttackerView(MAP, m, targets, cells, assigned, new int[] {-1, -1, -1, -1, -1}, arrival, stuck, clock);
        ReassignAttack re = new ReassignAttack(every, 2, blockedCount, minGap, restart);
        re.start(view, new SplittableRandom(1));
        Orders orders = new Orders(assigned);
        List<Integer> steps = new ArrayList<>();
        for (int t = 1; t <= 16; t++) {
            clock[0] = t;
            java.util.Arrays.fill(stuck, 0);
            if (t >= 1) {
                stuck[0] = t;          // still from the start: 2 at step 2
            }
            if (t >= 2) {
                stuck[1] = t - 1;      // 2 at step 3
            }
            if (t >= 8) {
                stuck[2] = t - 7;      // 2 at step 9
                stuck[3] = t - 7;
            }
            stuck[4] = t == 5 ? 2 : 0; // arrived: never counts
            int before = re.matchings();
            re.replan(view, orders);
            if (re.matchings() > before) {
                steps.add(t);
            }
        }
        return steps;
    }

    @Test
    void theOldRuleReMatchesOnEachNewlyBlockedAttacker() {
        // cadence 1, 6, 11, 16; early at 2, 3 (one attacker each) and 9
        assertEquals(List.of(1, 2, 3, 6, 9, 11, 16), matchSteps(5, 1, 1, false));
    }

    @Test
    void aCountOfNewlyBlockedAttackersFiresOnceTheyAddUp() {
        // attacker 0 at step 2 is one; attacker 1 at step 3 makes two; attackers 2 and 3 at step 9 two more
        assertEquals(List.of(1, 3, 6, 9, 11, 16), matchSteps(5, 2, 1, false));
        // any re-matching starts the count anew: step 6's cadence drops the two of steps 2-3, so three never add up
        assertEquals(List.of(1, 6, 11, 16), matchSteps(5, 3, 1, false));
        // with no cadence after step 1 they do: 1 + 1 + 2 at step 9
        assertEquals(List.of(1, 9), matchSteps(100, 3, 1, false));
    }

    @Test
    void restartingTheCadenceCountsFromTheEarlyReMatching() {
        // early at 3: the next cadence one at 8; early at 9: then 14
        assertEquals(List.of(1, 3, 8, 9, 14), matchSteps(5, 2, 1, true));
        // no early re-matching: the cadence as without restarting
        assertEquals(List.of(1, 6, 11, 16), matchSteps(5, 1_000_000, 1, true));
    }

    @Test
    void newlyBlockedAttackersWaitForTheMinimumGap() {
        // two blocked by step 3, but the gap of 4 from step 1 ends at step 5; two more at step 9, 4 after 5;
        // the cadence of 8 restarts at each: the next would be step 17
        assertEquals(List.of(1, 5, 9), matchSteps(8, 2, 4, true));
        // a gap longer than the cadence: only the cadence
        assertEquals(List.of(1, 9), matchSteps(8, 2, 9, false));
    }

    /** A re-matching on the last one's inputs is not redone; a defender's move makes it run again. */
    @Test
    void sameInputsAreNotMatchedAgain() {
        int m = 2;
        GridMap map = GridMap.fromRows("two", "...", "...", "...");
        int[] targets = {map.cell(0, 0), map.cell(0, 2)};
        int[] cells = {map.cell(2, 0), map.cell(2, 2), map.cell(1, 1)};
        int[] assigned = {map.cell(0, 2), map.cell(0, 0)}; // crossed: the first re-matching uncrosses them
        int[] clock = {1};
        AttackerView view = new AttackerView(map, m, targets, cells, assigned, new int[] {-1, -1}, new int[m], new int[m], clock);
        ReassignAttack re = new ReassignAttack(1, 3, 1, 1, false);
        re.start(view, new SplittableRandom(1));
        Orders orders = new Orders(assigned);
        re.replan(view, orders);
        assertEquals(map.cell(0, 0), orders.target(0));
        assertEquals(map.cell(0, 2), orders.target(1));
        System.arraycopy(new int[] {orders.target(0), orders.target(1)}, 0, assigned, 0, m); // the simulation takes the orders
        clock[0] = 2;
        re.replan(view, orders); // these inputs differ from step 1's (the targets changed): redone
        assertEquals(0, re.repeats());
        clock[0] = 3;
        re.replan(view, orders); // nothing moved since step 2: not redone, the orders as they were
        assertEquals(1, re.repeats());
        assertEquals(3, re.matchings());
        assertEquals(map.cell(0, 0), orders.target(0));
        assertEquals(2, orders.takeChanges(), "only step 1 changed orders");
        cells[2] = map.cell(0, 1); // the defender steps between the targets
        clock[0] = 4;
        re.replan(view, orders);
        assertEquals(1, re.repeats(), "a defender moved: matched again");
        assertEquals(4, re.matchings());
    }
}
