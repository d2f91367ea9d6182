package org.areaprotection.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.areaprotection.InputException;
import org.areaprotection.report.PaperReproduction;
import org.areaprotection.experiment.Progress;
import org.areaprotection.grid.GridMap;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Semantics;

/** {@code paper}: the embedded default job, the paper reproduced into results/. */
final class PaperCommand implements Command {
    /** Where the jar keeps copies of scenarios/ and maps/ (see pom.xml). */
    private static final String BUNDLE = "/area-protection/";

    @Override
    public String name() {
        return "paper";
    }

    @Override
    public String summary() {
        return "reproduce the paper: its matrix, the empty-map sweeps and the single instance, into results/";
    }

    @Override
    public String help() {
        return """
                usage: paper [--out DIR] [--threads N] [--scenarios DIR] [--resume]

                Runs the paper's main matrix (4 maps x 2 placements x 3 ratios x 10 seeds), the two empty-map
                sweeps and the single orthogonal-rooms instance, then writes into DIR each experiment's
                runs.csv, tables.md (Tables 1-4 beside the paper's numbers), figures/*.svg and an index page
                README.md that checks the paper's findings. Previous results in DIR are replaced.

                  --out DIR          output folder (default results)
                  --threads N        worker threads (default: all cores)
                  --scenarios DIR    where paper.scenario and the others are (default: ./scenarios if it
                                     exists, else the copies inside the jar)
                  --resume           keep finished rows of an interrupted earlier call
                  --semantics S      standard (default) or prototype: every run under the authors' 2017
                                     prototype's semantics, by default into results/prototype
                  --report-only      play nothing: rewrite tables, figures and README.md from the runs.csv
                                     files already in DIR (timings.md is left as it is); picks up
                                     DIR/prototype and DIR/crosscheck.md for the side-by-side sections
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws Exception {
        Args args = new Args("paper").option("--out").option("--threads").option("--scenarios").flag("--resume")
                .option(SemanticsFlag.FLAG).flag("--report-only").parse(argList);
        if (!args.positional().isEmpty()) {
            throw new InputException("unexpected argument '" + args.positional().get(0) + "' (see: paper --help)");
        }
        Semantics semantics = SemanticsFlag.of(args, Semantics.STANDARD);
        Path outDir = Path.of(args.get("--out", semantics == Semantics.PROTOTYPE ? "results/prototype" : "results"));
        int threads = args.getInt("--threads", Runtime.getRuntime().availableProcessors(), 1);
        Map<String, Scenario> scenarios = new LinkedHashMap<>();
        String dir = args.get("--scenarios", null);
        boolean fromRepo = dir != null || Files.isRegularFile(Path.of("scenarios", PaperReproduction.MATRIX + ".scenario"));
        for (String name : PaperReproduction.SCENARIOS) {
            if (fromRepo) {
                scenarios.put(name, Scenario.load(Path.of(dir == null ? "scenarios" : dir, name + ".scenario")));
            } else {
                scenarios.put(name, bundled(name));
            }
        }
        out.println("paper: scenarios from " + (fromRepo ? Path.of(dir == null ? "scenarios" : dir) : "the jar") + ", results into " + outDir);
        for (Scenario s : scenarios.values()) {
            SemanticsFlag.check(semantics, s.strategies(), s.params());
        }
        if (args.has("--report-only")) {
            PaperReproduction.writeReport(scenarios, outDir, Double.NaN, threads, semantics);
            out.println("paper: report rewritten from " + outDir);
            return 0;
        }
        double seconds = PaperReproduction.run(scenarios, outDir, threads, args.has("--resume"), err, Progress.stderrIsTerminal(),
                semantics);
        out.printf(Locale.ROOT, "paper: done in %.1f s; see %s%n", seconds, outDir.resolve("README.md"));
        return 0;
    }

    /** A scenario shipped inside the jar; its {@code ../maps/NAME} lines resolve to the bundled maps. */
    private static Scenario bundled(String name) {
        String text = resource("scenarios/" + name + ".scenario");
        return Scenario.parse(name + ".scenario", text, (path, where) -> {
            String p = path.startsWith("../") ? path.substring(3) : path;
            return GridMap.parse(Path.of(p).getFileName().toString(), resource(p));
        });
    }

    private static String resource(String path) {
        try (InputStream in = PaperCommand.class.getResourceAsStream(BUNDLE + path)) {
            if (in == null) {
                throw new InputException("the jar has no " + path + "; run from the repository or give --scenarios");
            }
            return new String(in.readAllBytes(), StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            throw new InputException("cannot read " + path + " from the jar: " + e.getMessage());
        }
    }
}
