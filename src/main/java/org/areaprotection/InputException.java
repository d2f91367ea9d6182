package org.areaprotection;

/**
 * Bad input from a user: a malformed map, scenario, plan or instance file, an impossible rectangle, a
 * bad parameter. The message is one line that names the file, line and column (or flag) at fault, ready
 * to be printed as it is; the command line turns it into exit code 2 without a stack trace.
 */
public class InputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InputException(String message) {
        super(message);
    }

    /** A problem at a place in a file: {@code file:line:column: message} (column 0 means "whole line"). */
    public static InputException at(String file, int line, int column, String message) {
        StringBuilder sb = new StringBuilder(file);
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return new InputException(sb.append(": ").append(message).toString());
    }
}
