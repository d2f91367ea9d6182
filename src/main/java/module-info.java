/**
 * The area-protection simulator (Ivanova and Surynek) as a library: maps, instances, strategies, the
 * simulation and experiments. The command line ({@code cli}), pictures ({@code render}), the reports
 * written from results ({@code report}: the paper's reproduction, tuning and experiment reports),
 * benchmarks ({@code bench}), the Hungarian method ({@code assignment}) and the mover's internals
 * ({@code move}) are not exported.
 */
module org.areaprotection {
    requires java.desktop;
    requires java.management;
    requires jdk.management; // the thread allocation counter of bench --only memory

    exports org.areaprotection;
    exports org.areaprotection.attack;
    exports org.areaprotection.experiment;
    exports org.areaprotection.grid;
    exports org.areaprotection.instance;
    exports org.areaprotection.scenario;
    exports org.areaprotection.sim;
    exports org.areaprotection.strategy;
}
