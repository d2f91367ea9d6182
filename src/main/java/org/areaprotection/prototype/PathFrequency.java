package org.areaprotection.prototype;

import java.util.List;

/** The prototype's SIM ({@code PathFreqStrategy} with {@code Square}); see the package's SIM notes. */
final class PathFrequency {
    private PathFrequency() {
    }

    static List<String> allocate(Match m) {
        SimpleAllocations.random(m, new JavaRandom(10));
        return List.of("prototype SIM (not yet: random fallback)");
    }
}
