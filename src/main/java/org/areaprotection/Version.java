package org.areaprotection;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

/**
 * The project's version, as Maven wrote it into the resource {@code version.txt} at build time (e.g.
 * {@code 0.1.0-SNAPSHOT}); the same as the jar manifest's {@code Implementation-Version}.
 */
public final class Version {
    private static final String VERSION = read();

    private Version() {
    }

    /** The version string; {@code unknown} outside a Maven build (the resource absent or unfilled). */
    public static String get() {
        return VERSION;
    }

    private static String read() {
        try (InputStream in = Version.class.getResourceAsStream("/org/areaprotection/version.txt")) {
            if (in != null) {
                String v = new String(in.readAllBytes(), StandardCharsets.UTF_8).strip();
                if (!v.isEmpty() && !v.contains("${") && !v.contains("\n")) {
                    return v;
                }
            }
        } catch (IOException e) {
            // fall through: no version known
        }
        return "unknown";
    }
}
