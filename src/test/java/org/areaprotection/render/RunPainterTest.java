package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RunPainterTest {
    private static final List<int[]> GROUP = List.of(new int[] {3 + 1 * 6, 4 + 1 * 6}); // cells (3,1) and (4,1)

    private static int at(RunPainter p, BufferedImage img, int x, int y) {
        int c = p.scene().map().cell(x, y);
        return Fixtures.rgb(img, p.centreX(c), p.centreY(c));
    }

    @Test
    void everyCellShowsItsOwnStateEvenWhenHalosOverlapAtOnePixelPerCell() {
        RunPainter p = new RunPainter(AsciiViewTest.scene(GROUP), 1);
        BufferedImage start = p.image(0);
        assertEquals(Ink.ATTACKER.rgb(), at(p, start, 0, 0));
        assertEquals(Ink.TARGET.rgb(), at(p, start, 1, 0), "a target beside an attacker keeps its colour");
        assertEquals(Ink.DEFENDER.rgb(), at(p, start, 3, 0));
        assertEquals(Ink.TARGET.rgb(), at(p, start, 4, 0));
        assertEquals(Ink.ATTACKER.rgb(), at(p, start, 5, 2));
        assertEquals(Ink.DEFENDER.rgb(), at(p, start, 0, 2));
        assertEquals(Ink.WALL.rgb(), at(p, start, 2, 1));
        BufferedImage end = p.image(1);
        assertEquals(Ink.CAPTURED.rgb(), at(p, end, 1, 0));
        assertEquals(Ink.DEFENDER.rgb(), at(p, end, 4, 0));
        assertEquals(Ink.ATTACKER.rgb(), at(p, end, 4, 2));
        assertEquals(Ink.DEFENDER.rgb(), at(p, end, 0, 2));
        assertEquals(Ink.ATTACKER.rgb(), at(p, end, 5, 2), "halo of the attacker at (4,2)");
        assertEquals(Ink.CAPTURED.rgb(), at(p, end, 0, 0), "halo of the arrived attacker at (1,0)");
        assertEquals(Ink.WALL.rgb(), at(p, end, 1, 1), "halos never cover walls");
        assertEquals(Ink.FREE.rgb(), at(p, end, 2, 2), "two cells from any agent");
    }

    @Test
    void largeCellsShowGoalRingsGroupOutlinesAndShapes() {
        RunPainter p = new RunPainter(AsciiViewTest.scene(GROUP), 10);
        RunPainter plain = new RunPainter(AsciiViewTest.scene(List.of()), 10);
        BufferedImage img = p.image(0);
        BufferedImage noGroups = plain.image(0);
        int g = p.scene().map().cell(3, 1); // a defender's goal inside the group
        int x = 3 * 10;
        int y = p.captionHeight() + 10;
        assertEquals(Ink.GROUP_EDGE.rgb(), Fixtures.rgb(img, x, y + 4), "left edge of the group");
        assertEquals(Ink.GOAL.rgb(), Fixtures.rgb(img, x + 1, y + 4), "goal ring inside the group edge");
        assertEquals(Ink.GROUP.rgb(), Fixtures.rgb(img, p.centreX(g), p.centreY(g)));
        assertEquals(Ink.GOAL.rgb(), Fixtures.rgb(noGroups, x, plain.captionHeight() + 10 + 4), "goal ring without groups");
        assertEquals(Ink.FREE.rgb(), Fixtures.rgb(noGroups, plain.centreX(g), plain.centreY(g)));
        // (4,1) is in the group but no goal: group colour, edge on top, bottom and right, none on its left
        int y41 = p.captionHeight() + 10;
        assertEquals(Ink.GROUP.rgb(), Fixtures.rgb(img, 40, y41 + 4), "no edge between the two group cells");
        assertEquals(Ink.GROUP_EDGE.rgb(), Fixtures.rgb(img, 44, y41));
        // a defender is a square reaching into its cell's corner, an attacker a disc that does not
        int d = p.scene().map().cell(3, 0);
        int a = p.scene().map().cell(0, 0);
        assertEquals(Ink.DEFENDER.rgb(), Fixtures.rgb(img, 3 * 10 + 1, p.captionHeight() + 1));
        assertEquals(Ink.ATTACKER.rgb(), Fixtures.rgb(img, p.centreX(a), p.centreY(a)));
        assertEquals(Ink.FREE.rgb(), Fixtures.rgb(img, 1, p.captionHeight() + 1));
        assertEquals(Ink.DEFENDER.rgb(), Fixtures.rgb(img, p.centreX(d), p.centreY(d)));
        // the arrived attacker at the end: dark square with an amber rim
        BufferedImage end = p.image(1);
        int t = p.scene().target(0);
        assertEquals(Ink.CAPTURED.rgb(), Fixtures.rgb(end, p.centreX(t), p.centreY(t)));
        assertEquals(Ink.TARGET.rgb(), Fixtures.rgb(end, 10, p.captionHeight()));
    }

    @Test
    void theCaptionChangesWithTheStepAndNothingElseIsRandom() {
        RunScene scene = RunScene.of(Fixtures.run(20));
        RunPainter p = new RunPainter(scene, 8);
        BufferedImage a = p.image(0);
        BufferedImage b = p.image(0);
        assertEquals(-1, Fixtures.firstDifference(a, b));
        // step 19 and step 20: different captions ("STEP 19/20" and "STEP 20/20"); compare the caption only
        BufferedImage s19 = p.image(19);
        BufferedImage s20 = p.image(20);
        boolean captionDiffers = false;
        for (int y = 0; y < p.captionHeight(); y++) {
            for (int x = 0; x < p.width(); x++) {
                captionDiffers |= Fixtures.rgb(s19, x, y) != Fixtures.rgb(s20, x, y);
            }
        }
        assertEquals(true, captionDiffers);
    }

    @Test
    void cellSizesAndLimits() {
        assertEquals(1, RunPainter.autoCellSize(512, 512));
        assertEquals(2, RunPainter.autoCellSize(256, 256));
        assertEquals(6, RunPainter.autoCellSize(100, 80));
        assertEquals(10, RunPainter.autoCellSize(64, 64));
        assertEquals(12, RunPainter.autoCellSize(20, 10));
        assertNull(RunPainter.checkSize(512, 512, 8));
        assertNotNull(RunPainter.checkSize(512, 512, 12));
        assertNotNull(RunPainter.checkSize(10, 10, 0));
        assertThrows(IllegalArgumentException.class, () -> new RunPainter(AsciiViewTest.scene(List.of()), RunPainter.MAX_CELL_SIZE + 1));
    }

    @Test
    void pngHoldsThePictureOfTheStep(@TempDir Path dir) throws IOException {
        RunScene scene = RunScene.of(Fixtures.run(20));
        RunPainter p = new RunPainter(scene, 7);
        Path png = dir.resolve("sub/snap.png");
        p.writePng(13, png);
        BufferedImage read = ImageIO.read(png.toFile());
        assertEquals(-1, Fixtures.firstDifference(p.image(13), read));
        assertNotEquals(-1, Fixtures.firstDifference(p.image(0), read));
        try (var files = Files.list(png.getParent())) {
            assertEquals(1, files.count(), "no temporary file left behind");
        }
    }
}
