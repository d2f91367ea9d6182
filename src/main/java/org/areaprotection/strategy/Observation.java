package org.areaprotection.strategy;

/**
 * What the defenders see during a run: the step about to be played by the defenders, everybody's
 * current cell and the current goals. Arrays are copies the strategy may keep.
 *
 * @param step           the step t (1..T) whose defenders' phase comes next
 * @param attackerCells  current cell of each attacker
 * @param defenderCells  current cell of each defender
 * @param defenderGoals  current goal of each defender
 */
public record Observation(DefenderView view, int step, int[] attackerCells, int[] defenderCells, int[] defenderGoals) {
}
