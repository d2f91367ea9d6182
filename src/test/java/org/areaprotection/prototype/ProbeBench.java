package org.areaprotection.prototype;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import org.areaprotection.Params;
import org.areaprotection.scenario.*;
import org.areaprotection.sim.*;
import org.areaprotection.strategy.Strategies;

public class ProbeBench {
    public static void main(String[] a) {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        Scenario sc = Scenario.load(Path.of("scenarios/paper.scenario"));
        Cell cell = sc.cell(a[0], a[1], Ratio.parse(a[2], "r"));
        Instance inst = cell.instance(1);
        for (int i = 0; i < 6; i++) {
            long c0 = mx.getCurrentThreadCpuTime();
            RunResult r = PrototypeRun.play(inst, Strategies.create(a[3], Params.empty()), Params.empty(), 1, false);
            System.out.println((mx.getCurrentThreadCpuTime() - c0) / 1e6 + " ms cpu, alloc " + r.allocationNanos() / 1e6 + " searches=" + r.searches() + " exp=" + r.expansions() + " arrived=" + r.arrived());
        }
    }
}
