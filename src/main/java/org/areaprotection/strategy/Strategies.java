package org.areaprotection.strategy;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Function;
import org.areaprotection.InputException;
import org.areaprotection.Params;

/**
 * The registry of strategies by name, used by {@code run}, the experiment runner and library users.
 * {@link #create} makes a fresh instance per run from the parameters; each strategy declares the
 * parameter keys it reads so that a misspelt key is an error.
 */
public final class Strategies {
    /** A registered strategy: its name, the parameter keys it reads, and a factory. */
    public record Entry(String name, Set<String> parameters, Function<Params, Strategy> factory) {
    }

    private static final Map<String, Entry> ENTRIES = new LinkedHashMap<>();

    static {
        register(new Entry(RandomStrategy.NAME, Set.of(), p -> new RandomStrategy()));
        register(new Entry(GreedyStrategy.NAME, Set.of(), p -> new GreedyStrategy()));
        register(new Entry(StrictGreedyStrategy.NAME, Set.of(), p -> new StrictGreedyStrategy()));
        register(new Entry(BottleneckStrategy.NAME, BottleneckStrategy.parameters(), BottleneckStrategy::fromParams));
        register(new Entry(MinCutStrategy.NAME, Set.of(MinCutStrategy.RACE_MARGIN), MinCutStrategy::from));
        register(new Entry(MultiStageStrategy.NAME, Set.of(MultiStageStrategy.EVERY, MultiStageStrategy.STUCK, MultiStageStrategy.SLACK,
                        MultiStageStrategy.RACE_MARGIN), MultiStageStrategy::from));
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
     * @param params all run parameters; keys starting with {@code name + "."} belong to this strategy
     *               and must be among those it declares
     * @throws InputException for an unknown name, an undeclared key with this strategy's prefix, or a
     *                        parameter value of the wrong type or range
     */
    public static Strategy create(String name, Params params) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(params, "params");
        Entry e = ENTRIES.get(name);
        if (e == null) {
            throw new InputException("unknown strategy '" + name + "' (known: " + String.join(", ", names()) + ")");
        }
        for (String key : params.asMap().keySet()) {
            if (key.startsWith(name + ".") && !e.parameters().contains(key)) {
                throw new InputException("unknown parameter " + key + " for strategy " + name
                        + (e.parameters().isEmpty() ? " (it takes none)" : " (known: " + String.join(", ", new TreeSet<>(e.parameters())) + ")"));
            }
        }
        return e.factory().apply(params);
    }

    /** Every parameter key any registered strategy reads. */
    public static Set<String> allParameters() {
        Set<String> keys = new TreeSet<>();
        for (Entry e : ENTRIES.values()) {
            keys.addAll(e.parameters());
        }
        return keys;
    }
}
