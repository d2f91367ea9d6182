package org.areaprotection.instance;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.areaprotection.sim.Instance;
import org.areaprotection.testing.RepoFiles;
import org.junit.jupiter.api.Test;

/** The instance file the README prints as its example is valid on the map it names. */
class ExampleInstanceTest {
    @Test
    void theReadmesInstanceFileLoadsOnItsMap() {
        Instance inst = InstanceFile.load(RepoFiles.file("maps/examples/room.instance"));
        assertEquals("room-64-64-8.map", inst.map().name());
        assertEquals(2, inst.attackers());
        assertEquals(1, inst.defenders());
        assertEquals(inst.map().cell(10, 24), inst.attackerStart(0));
        assertEquals(inst.map().cell(30, 20), inst.attackerTarget(1));
        assertEquals(inst.map().cell(5, 5), inst.defenderStart(0));
    }
}
