package org.areaprotection.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.areaprotection.Params;
import org.areaprotection.attack.AttackerStrategies;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.strategy.Strategies;

/**
 * The jobs of a scenario: every cell x seed x strategy (x attacker strategy, when the scenario has an
 * {@code attacker-strategies} line), in that nesting order.
 */
public final class ScenarioJobs {
    private ScenarioJobs() {
    }

    /** What a batch of a scenario's jobs comes from, for its record: the scenario's name and digest. */
    public static java.util.Map<String, String> origin(Scenario scenario) {
        return java.util.Map.of("scenario", scenario.name() + " " + scenario.digest());
    }

    /**
     * @param strategies the strategies to run; empty means the scenario's own list
     * @param extra      parameters given on the command line, on top of the scenario's
     */
    public static List<Job> of(Scenario scenario, List<String> strategies, Params extra) {
        Objects.requireNonNull(scenario, "scenario");
        if (strategies.isEmpty()) {
            scenario.requireKnownStrategies(Strategies.names()); // names the scenario's line
        }
        List<String> names = strategies.isEmpty() ? scenario.strategies() : strategies;
        Params params = scenario.params();
        for (var e : extra.asMap().entrySet()) {
            params = params.with(e.getKey(), e.getValue());
        }
        for (String s : names) {
            Strategies.create(s, params); // unknown names and parameters fail here, before any run
        }
        List<String> sides = scenario.attackerStrategies();
        for (String a : sides) {
            AttackerStrategies.create(a, params);
        }
        List<Job> jobs = new ArrayList<>();
        for (Cell cell : scenario.cells()) {
            for (long seed : scenario.seeds()) {
                for (String s : names) {
                    if (sides.isEmpty()) {
                        jobs.add(new Job(cell.mapName(), cell.placementLabel(), cell.ratio().toString(), cell.attackers(),
                                cell.defenders(), s, seed, cell.steps(), params, cell::instance));
                    }
                    for (String a : sides) { // two-sided: every defence against every attacker strategy
                        jobs.add(new Job(cell.mapName(), cell.placementLabel(), cell.ratio().toString(), cell.attackers(),
                                cell.defenders(), s, seed, cell.steps(), params, cell::instance, s, a));
                    }
                }
            }
        }
        return jobs;
    }
}
