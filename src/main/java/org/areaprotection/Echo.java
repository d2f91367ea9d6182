package org.areaprotection;

/**
 * How user-supplied text is echoed in messages: every message of an {@link InputException} is printed as
 * one line on stderr, so text taken from a flag or a file must not bring its own line breaks, terminal
 * control codes or a megabyte of binary with it. One place for the rule, so that all messages agree.
 */
public final class Echo {
    /** Longest echoed text, in characters, before it is cut with "...". */
    static final int MAX = 80;

    private Echo() {
    }

    /**
     * {@code text} in single quotes, escaped by {@link #escape} and cut to {@value #MAX} characters.
     * O(min(length, MAX)).
     */
    public static String quote(String text) {
        return text == null ? "(none)" : "'" + shown(text) + "'";
    }

    /** {@code text} escaped by {@link #escape} and cut to {@value #MAX} characters, without quotes. */
    public static String shown(String text) {
        boolean cut = text.length() > MAX;
        return escape(cut ? text.substring(0, MAX) : text) + (cut ? "..." : "");
    }

    /**
     * {@code text} with a backslash escape for everything that is not printable: {@code \n}, {@code \r},
     * {@code \t}, {@code \\xNN} for other control characters, {@code \\uNNNN} for U+FFFD (an undecodable
     * byte), unpaired surrogates and other unassigned or format characters. A backslash stays as it is
     * (file names on Windows have them). O(length).
     */
    public static String escape(String text) {
        StringBuilder sb = null;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            String esc = escaped(text, i);
            if (esc != null && sb == null) {
                sb = new StringBuilder(text.length() + 16).append(text, 0, i);
            }
            if (sb != null) {
                if (esc != null) {
                    sb.append(esc);
                } else {
                    sb.append(c);
                }
            }
        }
        return sb == null ? text : sb.toString();
    }

    /** The whole message as one printable line: control characters escaped, nothing else changed. */
    public static String oneLine(String message) {
        return message == null ? "" : escape(message);
    }

    private static String escaped(String text, int i) {
        char c = text.charAt(i);
        switch (c) {
            case '\n':
                return "\\n";
            case '\r':
                return "\\r";
            case '\t':
                return "\\t";
            default:
                break;
        }
        if (c < 0x20 || (c >= 0x7f && c < 0xa0)) {
            return String.format("\\x%02x", (int) c);
        }
        if (Character.isHighSurrogate(c) && i + 1 < text.length() && Character.isLowSurrogate(text.charAt(i + 1))) {
            return null;
        }
        if (Character.isLowSurrogate(c) && i > 0 && Character.isHighSurrogate(text.charAt(i - 1))) {
            return null;
        }
        int type = Character.getType(c);
        if (c == '\uFFFD' || Character.isSurrogate(c) || type == Character.UNASSIGNED || type == Character.FORMAT
                || type == Character.PRIVATE_USE || type == Character.LINE_SEPARATOR || type == Character.PARAGRAPH_SEPARATOR) {
            return String.format("\\u%04x", (int) c);
        }
        return null;
    }
}
