package org.areaprotection;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;

/** SHA-256 digests as records write them, {@code sha256:HEX}, fed piece by piece. Not thread-safe. */
public final class Digest {
    private final MessageDigest sha;

    public Digest() {
        try {
            sha = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e); // every JDK has SHA-256
        }
    }

    /** Adds the UTF-8 bytes of a text. */
    public Digest add(String text) {
        sha.update(text.getBytes(StandardCharsets.UTF_8));
        return this;
    }

    /** Adds one bit per entry, eight to a byte. */
    public Digest add(boolean[] bits) {
        byte[] packed = new byte[(bits.length + 7) / 8];
        for (int i = 0; i < bits.length; i++) {
            if (bits[i]) {
                packed[i >> 3] |= (byte) (1 << (i & 7));
            }
        }
        sha.update(packed);
        return this;
    }

    /** {@code sha256:HEX} of everything added; the digest starts afresh. */
    public String text() {
        return "sha256:" + HexFormat.of().formatHex(sha.digest());
    }
}
