package org.areaprotection.attack;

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

/**
 * The registry of attacker strategies by name, the mirror of
 * {@link org.areaprotection.strategy.Strategies}: {@code fixed} (the default, today's attackers),
 * {@code reassign} and {@code detour}, each with the parameters it declares ({@code reassign.*},
 * {@code detour.*}), which {@link org.areaprotection.strategy.Strategies#runParameters} lists with every
 * other run parameter.
 */
public final class AttackerStrategies {
    /** A registered attacker strategy: its name, its parameters and a factory. */
    public record Entry(String name, String summary, List<Parameter> parameters, Function<Params, AttackerStrategy> factory) {
        public Entry {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(summary, "summary");
            parameters = List.copyOf(parameters);
        }
    }

    private static final Map<String, Entry> ENTRIES = new LinkedHashMap<>();

    static {
        register(new Entry(FixedAttack.NAME, "each attacker walks to the target the instance gives it and waits when shut out",
                List.of(), p -> new FixedAttack()));
        register(new Entry(ReassignAttack.NAME, "re-matches attackers to free targets by least total distance around the defenders",
                ReassignAttack.PARAMETERS, ReassignAttack::new));
        register(new Entry(DetourAttack.NAME, "attackers whose way passes next to a defender go by the least-guarded way in",
                DetourAttack.PARAMETERS, DetourAttack::new));
    }

    private AttackerStrategies() {
    }

    private static void register(Entry e) {
        ENTRIES.put(e.name(), e);
    }

    /** {@code fixed}. */
    public static String defaultName() {
        return FixedAttack.NAME;
    }

    public static List<String> names() {
        return List.copyOf(ENTRIES.keySet());
    }

    public static Map<String, Entry> entries() {
        return Collections.unmodifiableMap(ENTRIES);
    }

    /** Whether {@code name} is registered. */
    public static boolean known(String name) {
        return ENTRIES.containsKey(name);
    }

    /** The message for an unknown name, naming the known ones. */
    public static String unknown(String name) {
        return "unknown attacker strategy '" + name + "' (known: " + String.join(", ", names()) + ")";
    }

    /**
     * A new attacker strategy for one run; the parameters are read by their declarations (the caller
     * checks the whole set against the catalogue).
     *
     * @throws InputException for an unknown name or a bad value of its keys
     */
    public static AttackerStrategy create(String name, Params params) {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(params, "params");
        Entry e = ENTRIES.get(name);
        if (e == null) {
            throw new InputException(unknown(name));
        }
        return e.factory().apply(params);
    }

    /** Every attacker strategy's parameters, in registration order. */
    public static List<Parameter> parameters() {
        List<Parameter> all = new ArrayList<>();
        for (Entry e : ENTRIES.values()) {
            all.addAll(e.parameters());
        }
        return List.copyOf(all);
    }
}
