package org.areaprotection.strategy;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Function;
import org.areaprotection.InputException;
import org.areaprotection.Parameter;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.move.MoverParameters;

/**
 * The registry of strategies by name, used by {@code run}, the experiment runner and library users, and
 * the catalogue of every run parameter ({@link #runParameters}: the mover's and each strategy's
 * declarations). {@link #create} makes a fresh instance per run from the parameters; a key no component
 * declares, or a bad value for any declared key, is an error.
 */
public final class Strategies {
    /** A registered strategy: its name, the parameters it declares, and a factory. */
    public record Entry(String name, List<Parameter> parameters, Function<Params, Strategy> factory) {
        public Entry {
            Objects.requireNonNull(name, "name");
            parameters = List.copyOf(parameters);
            for (Parameter p : parameters) {
                if (!p.owner().equals(name)) {
                    throw new IllegalArgumentException(p.key() + " is not a parameter of " + name);
                }
            }
        }
    }

    private static final Map<String, Entry> ENTRIES = new LinkedHashMap<>();

    static {
        register(new Entry(RandomStrategy.NAME, List.of(), p -> new RandomStrategy()));
        register(new Entry(GreedyStrategy.NAME, List.of(), p -> new GreedyStrategy()));
        register(new Entry(StrictGreedyStrategy.NAME, List.of(), p -> new StrictGreedyStrategy()));
        register(new Entry(BottleneckStrategy.NAME, StrategySettings.Bottleneck.PARAMETERS,
                p -> create(StrategySettings.Bottleneck.from(p))));
        register(new Entry(MinCutStrategy.NAME, StrategySettings.MinCut.PARAMETERS, p -> create(StrategySettings.MinCut.from(p))));
        register(new Entry(MultiStageStrategy.NAME, StrategySettings.MultiStage.PARAMETERS,
                p -> create(StrategySettings.MultiStage.from(p))));
    }

    private Strategies() {
    }

    private static void register(Entry e) {
        ENTRIES.put(e.name(), e);
    }

    /** The name used when none is given. */
    public static String defaultName() {
        return GreedyStrategy.NAME;
    }

    /** Registered names in registration order. */
    public static List<String> names() {
        return List.copyOf(ENTRIES.keySet());
    }

    public static Map<String, Entry> entries() {
        return Collections.unmodifiableMap(ENTRIES);
    }

    /**
     * A new strategy for one run.
     *
     * @param params the run's parameters (its strategy's, the mover's, maybe other strategies'); every key
     *               must be declared ({@link #runParameters}) and every value valid, whether or not this
     *               strategy reads it
     * @throws InputException for an unknown name, an undeclared key or a bad value
     */
    public static Strategy create(String name, Params params) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(params, "params");
        Entry e = ENTRIES.get(name);
        if (e == null) {
            throw new InputException("unknown strategy '" + name + "' (known: " + String.join(", ", names()) + ")");
        }
        params.check(runParameters());
        return e.factory().apply(params);
    }

    /** A new strategy for one run from typed settings. */
    public static Strategy create(StrategySettings settings) {
        Objects.requireNonNull(settings, "settings");
        if (settings instanceof StrategySettings.Bottleneck b) {
            return new BottleneckStrategy(b);
        } else if (settings instanceof StrategySettings.MinCut m) {
            return new MinCutStrategy(m.raceMargin());
        } else if (settings instanceof StrategySettings.MultiStage m) {
            return new MultiStageStrategy(m);
        }
        throw new IllegalArgumentException("no strategy for " + settings);
    }

    /**
     * Every declared run parameter: the mover's ({@code move.*}), then each strategy's in registration
     * order, then each attacker strategy's ({@link AttackerStrategies}). The one list that {@code run --help}, the scenario parser, {@code tune}, the simulation and
     * the README's tables use.
     */
    public static List<Parameter> runParameters() {
        List<Parameter> all = new ArrayList<>(MoverParameters.ALL);
        for (Entry e : ENTRIES.values()) {
            all.addAll(e.parameters());
        }
        all.addAll(AttackerStrategies.parameters());
        return List.copyOf(all);
    }
}
