package org.areaprotection.cli;

import java.util.Collection;
import org.areaprotection.Params;
import org.areaprotection.prototype.PrototypeRun;
import org.areaprotection.sim.Semantics;

/** {@code --semantics standard|prototype}, shared by run, experiment, paper and tune. */
final class SemanticsFlag {
    static final String FLAG = "--semantics";
    static final String HELP = """
              --semantics S          standard (default: this project's model) or prototype (the authors'
                                     2017 prototype reproduced run for run; random, greedy and bottleneck
                                     become its RND, GRD and SIM); a scenario's 'semantics =' line is the default
            """;

    private SemanticsFlag() {
    }

    static Args declare(Args args) {
        return args.option(FLAG);
    }

    /** The flag's value, or {@code def} when it is absent; an unknown value is an InputException. */
    static Semantics of(Args args, Semantics def) {
        String v = args.get(FLAG, null);
        return v == null ? def : Semantics.parse(v, FLAG);
    }

    /** Refuses, before any run, settings the chosen model cannot honour. */
    static void check(Semantics semantics, Collection<String> strategies, Params params) {
        if (semantics == Semantics.PROTOTYPE) {
            for (String s : strategies) {
                PrototypeRun.requireHonourable(s, params);
            }
        }
    }
}
