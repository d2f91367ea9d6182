package org.areaprotection;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Properties;

/** The project's version, as Maven wrote it into {@code version.properties} at build time (e.g. {@code 0.1.0}). */
public final class Version {
    private static final String VERSION = read();

    private Version() {
    }

    /** The version string; the same as the jar manifest's {@code Implementation-Version}. */
    public static String get() {
        return VERSION;
    }

    private static String read() {
        try (InputStream in = Version.class.getResourceAsStream("version.properties")) {
            if (in == null) {
                throw new IllegalStateException("version.properties is missing from the build");
            }
            Properties p = new Properties();
            p.load(in);
            return p.getProperty("version");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
