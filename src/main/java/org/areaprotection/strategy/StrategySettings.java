package org.areaprotection.strategy;

import java.util.List;
import org.areaprotection.Params;
import org.areaprotection.Parameter;

/**
 * The typed settings of the strategies that take parameters, each built from its declared
 * {@link Parameter}s (each record's {@code from(Params)}) or directly by a library user, and turned into a strategy by
 * {@link Strategies#create(StrategySettings)}:
 *
 * <pre>{@code
 * Strategy s = Strategies.create(new StrategySettings.Bottleneck(8, true, false, true));
 * }</pre>
 *
 * The records check their ranges, so a settings object always makes a valid strategy.
 */
public sealed interface StrategySettings {
    /** The registry name of the strategy these settings are for. */
    String strategy();

    /** The settings as run parameters, every key given: {@code from(toParams())} equals these settings. */
    Params toParams();

    /**
     * {@code bottleneck} (docs/model.md §5, see {@link BottleneckStrategy}).
     *
     * @param radius          largest radius R of the vicinity square
     * @param borderBlocked   cells off the map count as blocked
     * @param stopAtFirstMiss the loop ends at the first vertex with no bottleneck within R
     * @param rejectFalse     run the false-bottleneck test
     * @param searchBudget    attackers x cells up to which a path estimate is a bidirectional BFS; above it
     *                        A* with the Manhattan heuristic (another shortest path, far fewer cells)
     */
    record Bottleneck(int radius, boolean borderBlocked, boolean stopAtFirstMiss, boolean rejectFalse, long searchBudget)
            implements StrategySettings {
        public static final Parameter RADIUS = Parameter.integer("bottleneck.radius", 15, 1, 100,
                "largest radius R of the vicinity square (the authors' prototype used 15)");
        public static final Parameter BORDER_BLOCKED = Parameter.bool("bottleneck.borderBlocked", true,
                "cells off the map count as blocked, so a corridor along the edge is found; false clips the square to the map as the prototype did");
        public static final Parameter STOP_AT_FIRST_MISS = Parameter.bool("bottleneck.stopAtFirstMiss", false,
                "true ends the loop at the first vertex with no bottleneck within R, as the prototype did; false goes on with the next vertex");
        public static final Parameter REJECT_FALSE = Parameter.bool("bottleneck.rejectFalse", true,
                "run the false-bottleneck test of step 5; false is the paper's basic form");
        public static final Parameter SEARCH_BUDGET = Parameter.integer("bottleneck.searchBudget", 1L << 26, 0, Long.MAX_VALUE,
                "attackers x cells up to which a path estimate is a bidirectional BFS; above it A* (another shortest path, far faster)");
        public static final List<Parameter> PARAMETERS = List.of(RADIUS, BORDER_BLOCKED, STOP_AT_FIRST_MISS, REJECT_FALSE,
                SEARCH_BUDGET);
        /** The settings with every parameter at its default. */
        public static final Bottleneck DEFAULTS = from(Params.empty());

        public Bottleneck {
            checkRange(RADIUS, radius);
            checkRange(SEARCH_BUDGET, searchBudget);
        }

        /** These settings with the search budget at its default. */
        public Bottleneck(int radius, boolean borderBlocked, boolean stopAtFirstMiss, boolean rejectFalse) {
            this(radius, borderBlocked, stopAtFirstMiss, rejectFalse, 1L << 26);
        }

        /** @throws org.areaprotection.InputException for a bad value of one of its keys */
        public static Bottleneck from(Params p) {
            return new Bottleneck(RADIUS.intValue(p), BORDER_BLOCKED.booleanValue(p), STOP_AT_FIRST_MISS.booleanValue(p),
                    REJECT_FALSE.booleanValue(p), SEARCH_BUDGET.longValue(p));
        }

        @Override
        public String strategy() {
            return BottleneckStrategy.NAME;
        }

        @Override
        public Params toParams() {
            return Params.empty().with(RADIUS.key(), Integer.toString(radius)).with(BORDER_BLOCKED.key(), Boolean.toString(borderBlocked))
                    .with(STOP_AT_FIRST_MISS.key(), Boolean.toString(stopAtFirstMiss)).with(REJECT_FALSE.key(), Boolean.toString(rejectFalse))
                    .with(SEARCH_BUDGET.key(), Long.toString(searchBudget));
        }
    }

    /**
     * {@code min-cut} (see {@link MinCutStrategy}).
     *
     * @param raceMargin steps a defender must be ahead of the nearest attacker on a cut cell
     */
    record MinCut(int raceMargin) implements StrategySettings {
        public static final Parameter RACE_MARGIN = Parameter.integer("min-cut.raceMargin", 0, -100_000, 100_000,
                "steps a defender must be ahead of the nearest attacker; negative accepts late cells (a seal that may leak)")
                .formerly("min-cut.race-margin");
        public static final List<Parameter> PARAMETERS = List.of(RACE_MARGIN);
        public static final MinCut DEFAULTS = from(Params.empty());

        public MinCut {
            checkRange(RACE_MARGIN, raceMargin);
        }

        public static MinCut from(Params p) {
            return new MinCut(RACE_MARGIN.intValue(p));
        }

        @Override
        public String strategy() {
            return MinCutStrategy.NAME;
        }

        @Override
        public Params toParams() {
            return Params.empty().with(RACE_MARGIN.key(), Integer.toString(raceMargin));
        }
    }

    /**
     * {@code multi-stage} (see {@link MultiStageStrategy}).
     *
     * @param every      plan again every K steps (0: only on events)
     * @param stuck      steps without moving before a defender bound for a cut cell counts as stuck
     * @param slack      extra non-approaching moves a likely target may have
     * @param raceMargin as {@link MinCut#raceMargin()}, for every plan of the run
     * @param fieldBudget targets x cells up to which the learning step reads an exact BFS field per target;
     *                    above it Manhattan distances
     */
    record MultiStage(int every, int stuck, int slack, int raceMargin, long fieldBudget) implements StrategySettings {
        public static final Parameter EVERY = Parameter.integer("multi-stage.every", 10, 0, 1_000_000,
                "plan again every K steps (0: only on events)");
        public static final Parameter STUCK = Parameter.integer("multi-stage.stuck", 3, 1, 1_000_000,
                "steps without moving before a defender bound for a cut cell counts as stuck");
        public static final Parameter SLACK = Parameter.integer("multi-stage.slack", 2, 0, 1_000_000,
                "extra non-approaching moves a target may have and still count as an attacker's likely target");
        public static final Parameter RACE_MARGIN = Parameter.integer("multi-stage.raceMargin", 0, -100_000, 100_000,
                "as min-cut.raceMargin, for every plan of the run").formerly("multi-stage.race-margin");
        public static final Parameter FIELD_BUDGET = Parameter.integer("multi-stage.fieldBudget", 1L << 26, 0, Long.MAX_VALUE,
                "targets x cells up to which learning reads a BFS field per target (2^26: 256 MB); above it Manhattan distance");
        public static final List<Parameter> PARAMETERS = List.of(EVERY, STUCK, SLACK, RACE_MARGIN, FIELD_BUDGET);
        public static final MultiStage DEFAULTS = from(Params.empty());

        public MultiStage {
            checkRange(EVERY, every);
            checkRange(STUCK, stuck);
            checkRange(SLACK, slack);
            checkRange(RACE_MARGIN, raceMargin);
            checkRange(FIELD_BUDGET, fieldBudget);
        }

        /** These settings with the field budget at its default. */
        public MultiStage(int every, int stuck, int slack, int raceMargin) {
            this(every, stuck, slack, raceMargin, 1L << 26);
        }

        public static MultiStage from(Params p) {
            return new MultiStage(EVERY.intValue(p), STUCK.intValue(p), SLACK.intValue(p), RACE_MARGIN.intValue(p),
                    FIELD_BUDGET.longValue(p));
        }

        @Override
        public String strategy() {
            return MultiStageStrategy.NAME;
        }

        @Override
        public Params toParams() {
            return Params.empty().with(EVERY.key(), Integer.toString(every)).with(STUCK.key(), Integer.toString(stuck))
                    .with(SLACK.key(), Integer.toString(slack)).with(RACE_MARGIN.key(), Integer.toString(raceMargin))
                    .with(FIELD_BUDGET.key(), Long.toString(fieldBudget));
        }
    }

    private static void checkRange(Parameter p, long value) {
        try {
            p.check(Long.toString(value));
        } catch (org.areaprotection.InputException e) {
            throw new IllegalArgumentException(e.getMessage());
        }
    }
}
