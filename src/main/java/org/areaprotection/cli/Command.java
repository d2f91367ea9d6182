package org.areaprotection.cli;

import java.io.PrintStream;
import java.util.List;

/** One subcommand of the jar. {@code run} returns the process exit code; bad input is thrown as InputException. */
interface Command {
    String name();

    /** One line for the list of commands. */
    String summary();

    /** The full {@code --help} text. */
    String help();

    int run(List<String> args, PrintStream out, PrintStream err) throws Exception;
}
