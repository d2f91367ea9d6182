package org.areaprotection.move;

import java.util.Arrays;
import org.areaprotection.grid.DistanceField;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;

/**
 * A*'s heuristic for one run, chosen once from the instance (docs/model.md §4 asks for the exact static-map
 * distance; large runs may trade it for memory):
 * <ul>
 * <li>{@link ExactFields}: runs whose goals fit (distinct goals times cells at most the field budget)
 *     read the exact distance from the map's BFS field per goal;
 * <li>{@link TeamField}: by default above the budget, the larger of the Manhattan distance and the
 *     distance to the nearest goal of the agent's team (one field per team): cheap, and robust in dense
 *     crowds on long trips;
 * <li>{@link LazyExact}: with {@code lazyExact}, the same exact distances as the fields, from
 *     {@link LazyDistances} (computed only where A* asks, within {@link #LAZY_BUDGET}, kept in the map's
 *     scratch pool so later runs reuse what it learnt). Results are then those of the fields whatever
 *     the budget; the reverse searches can cost more than the moves when crowds are dense and trips long.
 * </ul>
 * All are consistent, so A* finishes a node when it pops it. The heuristic reads the mover's goal and
 * cell arrays (shared, never written here); the mover tells it when a goal changes.
 */
sealed interface GoalHeuristic {
    /** Storage, in ints, of the lazily computed distances of one mover (256 MB). */
    long LAZY_BUDGET = 1L << 26;

    /**
     * The heuristic these settings choose for a run with these goals.
     *
     * @param goal the mover's goal per agent (read, and re-read after {@link #goalChanged})
     * @param cell the mover's cell per agent
     */
    static GoalHeuristic choose(GridMap map, MoverSettings settings, int attackers, int[] goal, int[] cell, AStar astar,
            int[] occupant) {
        if (settings.fieldPerGoal(map, distinct(goal))) {
            return new ExactFields(map.distances(), goal, cell);
        }
        if (settings.lazyExact()) {
            return new LazyExact(map, goal, cell);
        }
        return new TeamField(map.distances(), attackers, goal, cell, astar, occupant);
    }

    /** Sets the request's heuristic to this agent's goal. */
    void aim(SearchRequest request, int agent);

    /** The static-map distance from the agent's cell to its goal, or {@link DistanceFields#UNREACHABLE}. */
    int staticDistance(int agent);

    /** The agent's goal has changed: forget what was derived from the old one. */
    void goalChanged(int agent);

    /** Gives pooled storage back to the map; the heuristic must not be used afterwards. */
    default void release(GridMap map) {
    }

    private static int distinct(int[] cells) {
        int[] sorted = cells.clone();
        Arrays.sort(sorted);
        int n = 0;
        for (int i = 0; i < sorted.length; i++) {
            if (i == 0 || sorted[i] != sorted[i - 1]) {
                n++;
            }
        }
        return n;
    }

    /** The exact distance from the goal's BFS field. */
    final class ExactFields implements GoalHeuristic {
        private final DistanceFields fields;
        private final int[] goal;
        private final int[] cell;
        private final DistanceField[] fieldOf; // per agent, null until asked (no view made per search)

        ExactFields(DistanceFields fields, int[] goal, int[] cell) {
            this.fields = fields;
            this.goal = goal;
            this.cell = cell;
            this.fieldOf = new DistanceField[goal.length];
        }

        private DistanceField field(int agent) {
            DistanceField f = fieldOf[agent];
            if (f == null) {
                f = fields.field(goal[agent]);
                fieldOf[agent] = f;
            }
            return f;
        }

        @Override
        public void aim(SearchRequest request, int agent) {
            request.field(field(agent), false);
        }

        @Override
        public int staticDistance(int agent) {
            return field(agent).at(cell[agent]);
        }

        @Override
        public void goalChanged(int agent) {
            fieldOf[agent] = null;
        }
    }

    /** The larger of the Manhattan distance and the distance to the nearest goal of the agent's team. */
    final class TeamField implements GoalHeuristic {
        private static final int[] NO_PATH_BUFFER = new int[0];
        private final DistanceFields fields;
        private final int attackers;
        private final int[] goal;
        private final int[] cell;
        private final AStar astar;
        private final int[] occupant;
        private final DistanceField[] teamFields = new DistanceField[2];
        private final SearchRequest request = new SearchRequest();

        TeamField(DistanceFields fields, int attackers, int[] goal, int[] cell, AStar astar, int[] occupant) {
            this.fields = fields;
            this.attackers = attackers;
            this.goal = goal;
            this.cell = cell;
            this.astar = astar;
            this.occupant = occupant;
        }

        /** Distances to the nearest goal of the team's agents, recomputed when a goal changes. */
        private DistanceField teamField(int agent) {
            int t = agent < attackers ? 0 : 1;
            if (teamFields[t] == null) {
                int lo = t == 0 ? 0 : attackers;
                int hi = t == 0 ? attackers : goal.length;
                teamFields[t] = fields.nearest(Arrays.copyOfRange(goal, lo, hi));
            }
            return teamFields[t];
        }

        @Override
        public void aim(SearchRequest r, int agent) {
            r.field(teamField(agent), true);
        }

        /** One A* search with agents ignored: runs too large for a field per goal never compute one. */
        @Override
        public int staticDistance(int agent) {
            // an empty output buffer: A* then reports the length without writing the path
            request.between(cell[agent], goal[agent]).field(teamField(agent), true).blocking(occupant, 0, 0);
            int len = astar.search(request, NO_PATH_BUFFER);
            return len < 0 ? DistanceFields.UNREACHABLE : len;
        }

        @Override
        public void goalChanged(int agent) {
            teamFields[agent < attackers ? 0 : 1] = null;
        }
    }

    /** The exact distance, computed lazily by reverse resumable A* per goal. */
    final class LazyExact implements GoalHeuristic {
        private final int[] goal;
        private final int[] cell;
        private final int[] goalSlot; // agent -> slot of its goal in lazy, -1 until asked
        private LazyDistances lazy;

        LazyExact(GridMap map, int[] goal, int[] cell) {
            this.goal = goal;
            this.cell = cell;
            this.goalSlot = new int[goal.length];
            Arrays.fill(goalSlot, -1);
            this.lazy = map.scratch().take(LazyDistances.class, () -> new LazyDistances(map, LAZY_BUDGET));
        }

        /** The agent's goal's slot in the lazy distances, its current cell steering their search. */
        private int slotOf(int agent) {
            int s = goalSlot[agent];
            if (s < 0) {
                s = lazy.slot(goal[agent], cell[agent]);
                goalSlot[agent] = s;
            }
            return s;
        }

        @Override
        public void aim(SearchRequest r, int agent) {
            r.lazy(lazy, slotOf(agent));
        }

        @Override
        public int staticDistance(int agent) {
            return lazy.distance(slotOf(agent), cell[agent]);
        }

        @Override
        public void goalChanged(int agent) {
            goalSlot[agent] = -1;
        }

        @Override
        public void release(GridMap map) {
            if (lazy != null) {
                map.scratch().give(lazy); // what it learnt is exact, so the next run may start from it
                lazy = null;
            }
        }
    }
}
