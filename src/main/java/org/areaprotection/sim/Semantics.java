package org.areaprotection.sim;

import java.util.Locale;
import org.areaprotection.InputException;

/**
 * Which model of play a run follows. {@link #STANDARD} is this project's (SPEC §3 and §4: phases
 * planned and checked as a whole, the registry's strategies). {@link #PROTOTYPE} is the authors' 2017
 * prototype reproduced run for run: agents move one at a time in list order, its A*, its replanning
 * rule, its fixed random generators, and RND, GRD and SIM as it computes them (see
 * {@code org.areaprotection.prototype.PrototypeRun}).
 */
public enum Semantics {
    STANDARD, PROTOTYPE;

    /** The name used on the command line and in scenario files. */
    public String key() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * Parses {@code standard} or {@code prototype}.
     *
     * @param where names the flag or file line in the message
     * @throws InputException for anything else
     */
    public static Semantics parse(String value, String where) {
        for (Semantics s : values()) {
            if (s.key().equals(value)) {
                return s;
            }
        }
        throw new InputException(where + ": unknown semantics '" + value + "' (known: standard, prototype)");
    }
}
