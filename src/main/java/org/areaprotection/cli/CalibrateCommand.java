package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.areaprotection.AtomicFile;
import org.areaprotection.InputException;
import org.areaprotection.calibration.Calibration;
import org.areaprotection.calibration.CalibrationReport;
import org.areaprotection.calibration.Candidate;
import org.areaprotection.calibration.Families;
import org.areaprotection.calibration.TargetTable;
import org.areaprotection.experiment.ExperimentRunner;
import org.areaprotection.experiment.Progress;
import org.areaprotection.grid.GridMap;
import org.areaprotection.scenario.Cell;
import org.areaprotection.scenario.Scenario;
import org.areaprotection.sim.Placement;
import org.areaprotection.sim.Semantics;

/** {@code calibrate SCENARIO --map NAME --out DIR (--windows FILE | --files A,B)}: choose the map that fits the targets. */
final class CalibrateCommand implements Command {
    @Override
    public String name() {
        return "calibrate";
    }

    @Override
    public String summary() {
        return "choose, from a family of candidate maps, the one whose baselines fit the paper's numbers";
    }

    @Override
    public String help() {
        return """
                usage: calibrate SCENARIO --map NAME --out DIR (--windows FILE[,FILE2] [--scale K[,K2]] [--size N] [--stride N]
                                 [--region X0,Y0,X1,Y1] [--orientations 1|8|r0,m1,...] [--free P] | --files A.map,B.map,...
                                 | --house W1,W2 [--damage none|ruins|holes|both|all] [--rooms B,C,...]) [--target CSV] [--fit RND,GRD]
                                 [--held-out SIM] [--seeds 1..5] [--coarse 2] [--test 6..10] [--keep 8] [--threads N]
                                 [--resume] [--close-pockets] [--semantics prototype]

                Plays the scenario's cells of map NAME (its placements, ratios, rectangles and counts) on every
                candidate map of the family and ranks the candidates by the root-mean-square gap between their
                mean arrivals and the target numbers on the fitted columns. Coarse to fine: every candidate on
                the first --coarse fitting seeds (DIR/coarse), the --keep best and the scenario's own map
                ('current') on all of them (DIR/fine); the best on all fitting seeds is chosen. The chosen map
                and the current one then play the fitted and held-out columns on the test seeds (DIR/test-*),
                under the fitting semantics and the other one; report DIR/calibration.md.

                Families (exactly one):
                  --windows FILE     the SIZE x SIZE windows of a large map (or of each map listed, comma-separated)
                                     whose top-left corners lie on a grid of step STRIDE (within REGION, corners
                                     inclusive), each in 1 or 8 orientations (r0-r3: 0-3 quarter turns clockwise;
                                     m0-m3: the same after a left-right mirror) or those named, e.g. r2,m1;
                                     --scale K[,K2] first reduces the map K:1 (K whole or with two decimals, e.g.
                                     5.12 brings 512 cells to 100; a block is free when at least half of it is;
                                     labels NAME-sK-...), each factor in turn; --free P[,P2] with a scale
                                     above 1: a block is free when at least P percent of it is (1-100;
                                     default 50; labels NAME-sK-fP-...), each share in turn; defaults: size
                                     of the scenario's map, stride 32, the whole map, 8 orientations, scale 1
                  --files A,B        these map files (they must be the scenario map's size for its rectangles)
                  --house W1,W2      MapMaker's house (orthogonal rooms, 71 x 61) with doors of these widths
                                     (1-7; the committed maps have 3), intact (house-dW), ruined (ruins-dW) or
                                     with the ruins' holes alone (holes-dW): --damage none, ruins, holes, both
                                     (none,ruins; the default), all, or a list; --rooms B,C,...: the separated
                                     placement's defenders in each of these rooms (A-C top, D-E middle, F-G
                                     bottom, H the hall; label suffix -sR) instead of the scenario's rectangle

                  --map NAME         the scenario's map to calibrate (required)
                  --out DIR          output folder (required); existing results need --resume
                  --target CSV       targets, header map,placement,ratio,COLUMNS (RND, GRD, SIM or strategy
                                     names); default: the paper's Tables 1-4
                  --fit A,B          the target columns fitted (default RND,GRD: random and greedy)
                  --held-out C       columns reported on the test seeds only (default: the target's other columns)
                  --seeds SEEDS      fitting seeds (default 1..5); --coarse N: the first N play on all candidates
                                     (default 2)
                  --test SEEDS       test seeds, disjoint from the fitting seeds (default 6..10)
                  --keep N           candidates refined on all fitting seeds (default 8)
                  --threads N        worker threads (default: all cores)
                  --resume           keep finished runs in DIR and play only what is missing
                  --close-pockets    block the free cells outside each candidate map's largest 4-connected
                                     component (as the committed maps are one component)
                  --semantics S      the semantics fitted under: prototype (default; the paper's numbers came from
                                     the prototype's code) or standard; the test stage plays both
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws Exception {
        Args args = new Args("calibrate").option("--map").option("--out").option("--windows").option("--size").option("--stride")
                .option("--region").option("--orientations").option("--files").option("--house").option("--damage").option("--rooms").option("--scale").option("--free").option("--target").option("--fit").option("--held-out")
                .option("--seeds").option("--coarse").option("--test").option("--keep").option("--threads").flag("--resume").flag("--close-pockets")
                .option(SemanticsFlag.FLAG).parse(argList);
        if (args.positional().size() != 1) {
            throw new InputException("calibrate needs exactly one scenario file (see: calibrate --help)");
        }
        if ((args.has("--windows") ? 1 : 0) + (args.has("--files") ? 1 : 0) + (args.has("--house") ? 1 : 0) != 1) {
            throw new InputException("give exactly one family: --windows FILE, --files A,B or --house W1,W2 (see: calibrate --help)");
        }
        for (String f : List.of("--damage", "--rooms")) {
            if (args.has(f) && !args.has("--house")) {
                throw new InputException(f + " belongs to --house");
            }
        }
        if (!args.has("--windows")) {
            for (String f : List.of("--size", "--stride", "--region", "--orientations", "--scale", "--free")) {
                if (args.has(f)) {
                    throw new InputException(f + " belongs to --windows");
                }
            }
        }
        String mapName = args.require("--map");
        Path outDir = Path.of(args.require("--out"));
        long[] fitSeeds = TuneCommand.seeds(args.get("--seeds", "1..5"), "--seeds");
        long[] testSeeds = TuneCommand.seeds(args.get("--test", "6..10"), "--test");
        for (long t : testSeeds) {
            if (Arrays.stream(fitSeeds).anyMatch(f -> f == t)) {
                throw new InputException("--seeds and --test share seed " + t + ": test seeds must not be used to choose");
            }
        }
        int coarse = args.getInt("--coarse", Math.min(2, fitSeeds.length), 1);
        if (coarse > fitSeeds.length) {
            throw new InputException("--coarse " + coarse + ": more than the " + fitSeeds.length + " fitting seeds");
        }
        int keep = args.getInt("--keep", 8, 1);
        int threads = args.getInt("--threads", Runtime.getRuntime().availableProcessors(), 1);
        Semantics semantics = args.has(SemanticsFlag.FLAG) ? SemanticsFlag.of(args, Semantics.PROTOTYPE) : Semantics.PROTOTYPE;
        List<String> fit = columns(args.get("--fit", "RND,GRD"), "--fit");
        TargetTable target = args.has("--target") ? TargetTable.load(Path.of(args.get("--target", null))) : TargetTable.paper();
        List<String> heldOut = new ArrayList<>();
        if (args.has("--held-out")) {
            heldOut.addAll(columns(args.get("--held-out", null), "--held-out"));
        } else {
            target.columns().stream().filter(col -> !fit.contains(col)).forEach(heldOut::add);
        }
        for (String col : heldOut) {
            if (fit.contains(col)) {
                throw new InputException("--held-out " + col + " is also fitted (--fit)");
            }
        }

        Scenario scenario = Scenario.load(Path.of(args.positional().get(0)));
        target.requireCells(scenario);
        List<String> strategies = new ArrayList<>();
        fit.forEach(col -> strategies.add(TargetTable.strategyOf(col)));
        heldOut.forEach(col -> strategies.add(TargetTable.strategyOf(col)));
        for (Semantics s : Semantics.values()) {
            SemanticsFlag.check(s, strategies.stream().filter(x -> org.areaprotection.strategy.Strategies.names().contains(x)).toList(),
                    scenario.params());
        }
        if (!scenario.mapNames().contains(mapName)) {
            throw new InputException("--map " + mapName + ": not a map of scenario " + scenario.name() + " (maps "
                    + String.join(" ", scenario.mapNames()) + ")");
        }
        List<Candidate> family;
        if (args.has("--windows")) {
            family = new ArrayList<>();
            List<Integer> scales = new ArrayList<>();
            for (String k : args.get("--scale", "1").split(",", -1)) {
                scales.add(Families.scale(k));
            }
            List<Integer> frees = new ArrayList<>();
            for (String p : args.get("--free", Integer.toString(org.areaprotection.scenario.MapWindow.HALF_FREE)).split(",", -1)) {
                int free;
                try {
                    free = Integer.parseInt(p.trim());
                } catch (NumberFormatException e) {
                    throw new InputException("--free " + args.get("--free", null) + ": expected percents such as 25,50 (1..100)");
                }
                if (frees.contains(free)) {
                    throw new InputException("--free " + args.get("--free", null) + ": percent " + free + " twice");
                }
                frees.add(free);
            }
            if (args.has("--free") && scales.contains(100)) {
                throw new InputException("--free belongs to a --scale above 1 (a block of one cell is free or not whatever the share)");
            }
            GridMap current = scenario.map(mapName);
            int size = args.getInt("--size", Math.max(current.width(), current.height()), 1);
            int stride = args.getInt("--stride", 32, 1);
            List<Integer> orientations = Families.orientations(args.get("--orientations", "8"));
            for (String f : args.get("--windows", null).split(",", -1)) {
                if (f.isBlank()) {
                    throw new InputException("--windows " + args.get("--windows", null) + ": an empty file name");
                }
                Path file = Path.of(f.trim());
                GridMap whole = GridMap.load(file);
                String base = file.getFileName().toString().replaceFirst("\\.map$", "").replaceAll("[^A-Za-z0-9._+-]", "_");
                for (int scale : scales) {
                    for (int free : frees) {
                        GridMap source = Families.reduced(whole, scale, free);
                        boolean half = free == org.areaprotection.scenario.MapWindow.HALF_FREE;
                        String name = base + Families.reducedSuffix(scale, free);
                        String what = scale == 100 ? base : file.getFileName() + " reduced " + Families.scaleText(scale) + ":1"
                                + (half ? "" : " (a block free when " + free + "% of it is)");
                        family.addAll(Families.windows(source, name, what, size, stride, region(args.get("--region", null)), orientations));
                    }
                }
            }
        } else if (args.has("--house")) {
            List<Integer> widths = new ArrayList<>();
            for (String w : args.get("--house", "").split(",", -1)) {
                try {
                    widths.add(Integer.parseInt(w.trim()));
                } catch (NumberFormatException e) {
                    throw new InputException("--house " + args.get("--house", "") + ": expected door widths such as 2,3,4");
                }
            }
            List<String> rooms = args.has("--rooms") ? Arrays.stream(args.get("--rooms", "").split(",", -1)).map(String::trim).toList()
                    : List.of();
            Placement separated = scenario.cells().stream().filter(cell -> cell.mapName().equals(mapName)
                    && cell.placement().equals("separated")).map(Cell::areas).findFirst().orElse(null);
            family = Families.houses(widths, Families.damages(args.get("--damage", "both")), rooms, separated);
        } else {
            List<Path> files = new ArrayList<>();
            for (String f : args.get("--files", "").split(",", -1)) {
                if (!f.isBlank()) {
                    files.add(Path.of(f.trim()));
                }
            }
            family = Families.files(files);
        }

        if (args.has("--close-pockets")) {
            family = Families.closePockets(family);
        }
        long t0 = System.nanoTime();
        boolean terminal = Progress.stderrIsTerminal();
        Calibration.Result r = Calibration.run(new Calibration.Config(scenario, mapName, family, target, fit, heldOut, fitSeeds, coarse,
                testSeeds, keep, semantics), outDir, new ExperimentRunner.Options(threads, args.has("--resume"), 1, 1, semantics),
                (label, total) -> new Progress("calibrate " + label, total, err, terminal));
        Path report = outDir.resolve(CalibrationReport.FILE);
        AtomicFile.writeText(report, CalibrationReport.markdown(r));
        out.print(CalibrationReport.summary(r));
        out.printf(Locale.ROOT, "%d runs played in %.1f s; report %s%n", r.ran(), (System.nanoTime() - t0) / 1e9, report);
        return 0;
    }

    private static List<String> columns(String text, String flag) {
        List<String> cols = new ArrayList<>();
        for (String s : text.split(",", -1)) {
            String col = s.trim();
            if (col.isEmpty() || cols.contains(col)) {
                throw new InputException(flag + " " + text + ": " + (col.isEmpty() ? "an empty column name" : "column " + col + " twice"));
            }
            cols.add(col);
        }
        return cols;
    }

    private static int[] region(String text) {
        if (text == null) {
            return null;
        }
        String[] f = text.split(",", -1);
        if (f.length != 4) {
            throw new InputException("--region " + text + ": expected X0,Y0,X1,Y1");
        }
        int[] r = new int[4];
        for (int i = 0; i < 4; i++) {
            try {
                r[i] = Integer.parseInt(f[i].trim());
            } catch (NumberFormatException e) {
                throw new InputException("--region " + text + ": expected four whole numbers X0,Y0,X1,Y1");
            }
        }
        return r;
    }
}
