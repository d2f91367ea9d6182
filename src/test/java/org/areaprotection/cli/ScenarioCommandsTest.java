package org.areaprotection.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.areaprotection.render.MapPicture;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.areaprotection.testing.Cli;
import org.areaprotection.testing.Cli.Outcome;

/** {@code run --scenario} and {@code render} from the command line, including exit code 2 on bad input. */
class ScenarioCommandsTest {
    static String lastLine(String s) {
        List<String> lines = s.lines().toList();
        return lines.get(lines.size() - 1);
    }

    @Test
    void runOfAScenarioCellEqualsRunWithTheSameRectanglesAsFlags() {
        Outcome cell = Cli.run("run", "--scenario", "scenarios/paper.scenario", "--map-name", "dark-forest", "--placement", "separated",
                "--ratio", "1:10", "--seed", "4");
        assertEquals(0, cell.code(), cell.err());
        assertTrue(cell.out().startsWith("cell dark-forest separated 1:10 (100 attackers, 10 defenders, 150 steps)\n"), cell.out());
        Outcome flags = Cli.run("run", "--map", "maps/dark-forest.map", "--attackers", "100", "--defenders", "10",
                "--attacker-area", "70,55,89,74", "--defender-area", "10,8,29,27", "--target-area", "1,60,20,79",
                "--steps", "150", "--seed", "4");
        assertEquals(0, flags.code(), flags.err());
        assertTrue(lastLine(cell.out()).startsWith("result arrived="));
        assertEquals(lastLine(flags.out()), lastLine(cell.out()));
    }

    @Test
    void aScenarioWithOneChoicePerFlagNeedsNoFlags() {
        Outcome r = Cli.run("run", "--scenario", "scenarios/single-orthogonal-rooms.scenario");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("cell orthogonal-rooms overlap 1:1 (100 attackers, 100 defenders, 150 steps)"), r.out());
        Outcome sweep = Cli.run("run", "--scenario", "scenarios/empty-opposite.scenario", "--placement", "opposite@50", "--seed", "2");
        assertEquals(0, sweep.code(), sweep.err());
        assertTrue(sweep.out().startsWith("cell empty opposite@50 1:1"), sweep.out());
    }

    @Test
    void badChoicesAndFlagMixesExitWithCodeTwo() {
        assertOneLineError(Cli.run("run", "--scenario", "scenarios/paper.scenario", "--map-name", "ruins", "--ratio", "1:2"),
                "area-protection run: missing --placement: scenarios/paper.scenario offers overlap, separated");
        assertOneLineError(Cli.run("run", "--scenario", "scenarios/paper.scenario", "--map-name", "nowhere", "--placement", "overlap",
                "--ratio", "1:2"), "area-protection run: scenarios/paper.scenario: no map 'nowhere' (maps: orthogonal-rooms, ruins, waterfront, dark-forest)");
        assertOneLineError(Cli.run("run", "--scenario", "scenarios/paper.scenario", "--map-name", "ruins", "--placement", "overlap",
                "--ratio", "1:3"), "area-protection run: scenarios/paper.scenario: no ratio 1:3 (ratios: 1:1, 1:2, 1:10)");
        assertOneLineError(Cli.run("run", "--scenario", "scenarios/single-orthogonal-rooms.scenario", "--attackers", "5"),
                "area-protection run: --attackers cannot be combined with --scenario (the scenario cell defines it)");
        assertOneLineError(Cli.run("run", "--map", "maps/empty.map", "--ratio", "1:2"), "area-protection run: --ratio needs --scenario FILE");
    }

    @Test
    void malformedScenarioFilesGiveOneLineNamingFileAndLine(@TempDir Path dir) throws IOException {
        String good = Files.readString(Path.of("scenarios/single-orthogonal-rooms.scenario"));
        Path maps = dir.resolve("maps");
        Files.createDirectories(maps);
        Files.copy(Path.of("maps/orthogonal-rooms.map"), maps.resolve("orthogonal-rooms.map"));
        Path scenarios = dir.resolve("scenarios");
        Files.createDirectories(scenarios);
        int line = lineOf(good, "steps = 150");
        String[][] cases = {
            {"steps = 150", "stepz = 150", ":" + line + ":1: unknown key 'stepz'"},
            {"steps = 150", "steps = 15O", ":" + line + ":9: '15O' is not an integer"},
            {"map.orthogonal-rooms.overlap.targets = 50,40,69,59\n", "", ":" + lineOf(good, "map.orthogonal-rooms.file") + ": missing rectangle"},
            {"map.orthogonal-rooms.overlap.targets = 50,40,69,59", "map.orthogonal-rooms.overlap.targets = 50,40,71,59",
                ":" + lineOf(good, "map.orthogonal-rooms.overlap.targets") + ":40: rectangle 50,40,71,59 is off the map"},
            {"map.orthogonal-rooms.overlap.targets = 50,40,69,59", "map.orthogonal-rooms.overlap.targets = 50,40,69,41",
                ":" + lineOf(good, "map.orthogonal-rooms.overlap.targets") + ":40: map 'orthogonal-rooms' placement 'overlap': targets' rectangle"},
        };
        for (String[] c : cases) {
            assertTrue(good.contains(c[0]), c[0]);
            Path f = scenarios.resolve("bad.scenario");
            Files.writeString(f, good.replace(c[0], c[1]));
            for (String command : List.of("run", "render")) {
                Outcome r = command.equals("run") ? Cli.run("run", "--scenario", f.toString())
                        : Cli.run("render", "--scenario", f.toString(), "--png", dir.resolve("x.png").toString());
                assertOneLineError(r, "area-protection " + command + ": " + f + c[2]);
            }
        }
        assertFalse(Files.exists(dir.resolve("x.png")));
    }

    @Test
    void renderWritesAPictureWithTheRectanglesWhereTheyBelong(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("rooms.png");
        Outcome r = Cli.run("render", "--scenario", "scenarios/paper.scenario", "--map-name", "orthogonal-rooms", "--placement", "overlap",
                "--scale", "8", "--png", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        int s = 8;
        int left = 8;
        int top = 8 + 22; // margin + title line
        // wall cell (0,0), free cell (30,30) away from every rectangle
        assertEquals(0x35353B, rgb(img, left + 4, top + 4));
        assertEquals(0xECEAE2, rgb(img, left + 30 * s + 4, top + 30 * s + 4));
        // attackers' rectangle 1,1,20,20: red outline at its corner, the defenders' blue just inside it (overlap)
        assertEquals(MapPicture.Role.ATTACKERS.color().getRGB() & 0xFFFFFF, rgb(img, left + 1 * s, top + 10 * s));
        assertEquals(MapPicture.Role.DEFENDERS.color().getRGB() & 0xFFFFFF, rgb(img, left + 1 * s + 5, top + 10 * s));
        // targets' rectangle 50,40,69,59: orange outline on its right edge
        assertEquals(MapPicture.Role.TARGETS.color().getRGB() & 0xFFFFFF, rgb(img, left + 70 * s - 1, top + 50 * s));
        assertEquals(71 * s + 16, img.getWidth());

        assertOneLineError(Cli.run("render", "--map", "maps/empty.map", "--target-area", "0,0,150,5", "--png", png.toString()),
                "area-protection render: --target-area 0,0,150,5 is off the map (150 x 50: x in 0..149, y in 0..49)");
        assertOneLineError(Cli.run("render", "--map", "maps/empty.map", "--bogus", "--png", png.toString()),
                "area-protection render: unknown flag --bogus for 'render' (see: render --help)");
    }

    private static int rgb(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) & 0xFFFFFF;
    }

    private static int lineOf(String text, String prefix) {
        List<String> lines = text.lines().toList();
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).startsWith(prefix)) {
                return i + 1;
            }
        }
        throw new AssertionError(prefix);
    }

    private static void assertOneLineError(Outcome r, String expectedStart) {
        assertEquals(2, r.code(), r.out() + r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().startsWith(expectedStart), "expected '" + expectedStart + "...' but got '" + r.err().strip() + "'");
    }
}
