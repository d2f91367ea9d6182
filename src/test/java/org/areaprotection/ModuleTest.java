package org.areaprotection;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.module.ModuleDescriptor;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/** The library's public surface: the packages a user needs are exported, the internals are not. */
class ModuleTest {
    @Test
    void exportsTheLibraryPackagesOnly() {
        Module module = Params.class.getModule();
        assertTrue(module.isNamed(), "the tests run in the named module (Surefire's module path)");
        ModuleDescriptor d = module.getDescriptor();
        assertEquals("org.areaprotection", d.name());
        Set<String> exported = new TreeSet<>();
        for (ModuleDescriptor.Exports e : d.exports()) {
            assertTrue(e.targets().isEmpty(), e + " is qualified");
            exported.add(e.source());
        }
        assertEquals(Set.of("org.areaprotection", "org.areaprotection.attack", "org.areaprotection.experiment", "org.areaprotection.grid",
                "org.areaprotection.instance", "org.areaprotection.scenario", "org.areaprotection.sim",
                "org.areaprotection.strategy"), exported);
        for (String internal : new String[] {"cli", "render", "report", "bench", "move"}) {
            assertTrue(d.packages().contains("org.areaprotection." + internal), internal);
        }
    }
}
