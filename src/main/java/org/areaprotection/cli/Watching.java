package org.areaprotection.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import org.areaprotection.InputException;
import org.areaprotection.OutputSet;
import org.areaprotection.grid.GridMap;
import org.areaprotection.render.AsciiView;
import org.areaprotection.render.GifWriter;
import org.areaprotection.render.RunPainter;
import org.areaprotection.render.RunScene;

/**
 * The flags for watching a run, shared by {@code run} and {@code replay}: {@code --gif}, {@code --gif-every},
 * {@code --gif-delay}, {@code --png}, {@code --at}, {@code --ascii}, {@code --cell-size}. {@link #check}
 * validates them before anything is played, so a bad flag never costs a long run; {@link #write}
 * produces the pictures afterwards.
 */
final class Watching {
    static final String HELP = """
              --gif FILE             write an animated GIF of the run: one frame per kept step
              --gif-every K          keep every K-th step in the GIF (default 1; the start and the
                                     last step are always kept)
              --gif-delay MS         time per GIF frame in milliseconds (default %d)
              --png FILE             write one picture as PNG: the configuration after step --at
              --at STEP              the step --png and --ascii show, 0 (start) .. T (default T)
              --ascii                print the configuration after step --at as text (maps up to %d
                                     columns)
              --cell-size N          pixels per cell in pictures, 1..%d (default: the map's longer side
                                     about 640 pixels, 1 for 512 x 512, 12 at most)
            """.formatted(GifWriter.DEFAULT_DELAY_MS, AsciiView.MAX_WIDTH, RunPainter.MAX_CELL_SIZE);

    private Watching() {
    }

    static Args declare(Args args) {
        return args.option("--gif").option("--gif-every").option("--gif-delay").option("--png").option("--at")
                .flag("--ascii").option("--cell-size");
    }

    /** True when any picture or view was asked for. */
    static boolean wanted(Args args) {
        return args.has("--gif") || args.has("--png") || args.has("--ascii");
    }

    /**
     * Checks the watching flags for a run of {@code steps} steps on {@code map}.
     *
     * @return whether anything is to be drawn (the run must then be recorded)
     * @throws InputException naming the flag at fault
     */
    static boolean check(Args args, GridMap map, int steps) {
        boolean gif = args.has("--gif");
        boolean png = args.has("--png");
        boolean ascii = args.has("--ascii");
        for (String f : new String[] {"--gif-every", "--gif-delay"}) {
            if (args.has(f) && !gif) {
                throw new InputException(f + " needs --gif FILE");
            }
        }
        if (args.has("--at") && !png && !ascii) {
            throw new InputException("--at needs --png FILE or --ascii");
        }
        if (args.has("--cell-size") && !gif && !png) {
            throw new InputException("--cell-size needs --gif FILE or --png FILE");
        }
        args.getInt("--gif-every", 1, 1);
        int delay = args.getInt("--gif-delay", GifWriter.DEFAULT_DELAY_MS, 10);
        if (delay > 65_000) {
            throw new InputException("--gif-delay " + delay + ": at most 65000 ms");
        }
        int at = args.getInt("--at", steps, 0);
        if (at > steps) {
            throw new InputException("--at " + at + ": the run has only " + steps + " steps (0 = start .. " + steps + ")");
        }
        if (gif || png) {
            int cs = cellSize(args, map);
            String why = RunPainter.checkSize(map.width(), map.height(), cs);
            if (why != null) {
                throw new InputException("--cell-size " + cs + ": " + why);
            }
        }
        if (ascii && map.width() > AsciiView.MAX_WIDTH) {
            throw new InputException("--ascii draws maps up to " + AsciiView.MAX_WIDTH + " columns; " + map.name() + " has "
                    + map.width() + " (use --png FILE)");
        }
        return gif || png || ascii;
    }

    private static int cellSize(Args args, GridMap map) {
        return args.getInt("--cell-size", RunPainter.autoCellSize(map.width(), map.height()), 1);
    }

    /**
     * Stages the GIF and PNG in {@code outputs} and prints the terminal view the flags ask for; call after
     * {@link #check}. The files are in place once the caller commits the set.
     */
    static void write(Args args, RunScene scene, OutputSet outputs, PrintStream out) {
        GridMap map = scene.map();
        int at = args.getInt("--at", scene.steps(), 0);
        RunPainter painter = null;
        if (args.has("--gif")) {
            RunPainter gifPainter = new RunPainter(scene, cellSize(args, map));
            painter = gifPainter;
            Path file = Path.of(args.get("--gif", null));
            int[] steps = scene.keptSteps(args.getInt("--gif-every", 1, 1));
            int delay = args.getInt("--gif-delay", GifWriter.DEFAULT_DELAY_MS, 10);
            long bytes = outputs.write(file, o -> GifWriter.write(gifPainter, steps, delay, o));
            out.println("gif " + file + ": " + steps.length + " frames, " + painter.width() + " x " + painter.height()
                    + " pixels, " + size(bytes));
        }
        if (args.has("--png")) {
            RunPainter pngPainter = painter != null ? painter : new RunPainter(scene, cellSize(args, map));
            Path file = Path.of(args.get("--png", null));
            long bytes = outputs.write(file, o -> pngPainter.writePng(at, o));
            out.println("png " + file + ": step " + at + ", " + pngPainter.width() + " x " + pngPainter.height() + " pixels, "
                    + size(bytes));
        }
        if (args.has("--ascii")) {
            out.print(AsciiView.draw(scene, at));
        }
    }

    private static String size(long b) {
        return b >= 1 << 20 ? String.format(java.util.Locale.ROOT, "%.1f MB", b / (double) (1 << 20))
                : String.format(java.util.Locale.ROOT, "%.1f kB", b / 1024.0);
    }
}
