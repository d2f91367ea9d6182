package org.areaprotection.testing;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import org.junit.jupiter.api.Tag;

/**
 * Marks a test class or method that takes seconds rather than milliseconds (JUnit tag {@code slow}). Slow
 * tests stay in the default run; {@code mvn test -DexcludedGroups=slow} leaves them out for a quick check.
 */
@Target({ElementType.TYPE, ElementType.METHOD})
@Retention(RetentionPolicy.RUNTIME)
@Tag("slow")
public @interface Slow {
}
