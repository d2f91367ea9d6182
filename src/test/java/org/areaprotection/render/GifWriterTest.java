package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;

import org.areaprotection.sim.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class GifWriterTest {
    private static byte[] gif(RunPainter painter, int[] steps, int delayMs) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        GifWriter.write(painter, steps, delayMs, out);
        return out.toByteArray();
    }

    @ParameterizedTest(name = "every {0} at {1} px per cell")
    @CsvSource({"1, 8", "4, 8", "3, 1", "7, 5", "1, 12"})
    void decodesIntoOneFramePerKeptStepEachEqualToThePictureOfThatStep(int every, int cellSize) throws IOException {
        RunScene scene = RunScene.of(Fixtures.run(20));
        RunPainter painter = new RunPainter(scene, cellSize);
        int[] steps = scene.keptSteps(every);
        Fixtures.Gif gif = Fixtures.decode(gif(painter, steps, 100));

        assertEquals(steps.length, gif.frames().size());
        assertEquals(painter.width(), gif.width());
        assertEquals(painter.height(), gif.height());
        assertTrue(gif.loops(), "NETSCAPE2.0 loop-forever extension");
        for (int k = 0; k < steps.length; k++) {
            assertEquals(-1, Fixtures.firstDifference(painter.image(steps[k]), gif.frames().get(k)),
                    "frame " + k + " (step " + steps[k] + ") as a viewer composes it");
        }
        assertEquals(100, gif.delaysCs().get(0));
        assertEquals(200, gif.delaysCs().get(steps.length - 1));
        if (steps.length > 2) {
            assertEquals(10, gif.delaysCs().get(1));
        }
    }

    @Test
    void firstAndLastFramesShowStartAndEndConfigurationsAtTheAgentsCells() throws IOException {
        RunResult result = Fixtures.run(20);
        RunScene scene = RunScene.of(result);
        int m = scene.attackers();
        int arrived = result.arrived();
        assertTrue(arrived > 0 && arrived < m, "the fixture needs arrived and travelling attackers, got " + arrived);
        for (int cellSize : new int[] {1, 4, 10}) {
            RunPainter painter = new RunPainter(scene, cellSize);
            Fixtures.Gif gif = Fixtures.decode(gif(painter, scene.keptSteps(5), 100));
            BufferedImage first = gif.frames().get(0);
            BufferedImage last = gif.frames().get(gif.frames().size() - 1);
            int[] start = scene.trajectory().frame(0);
            int[] end = result.finalCells();
            int moved = 0;
            for (int i = 0; i < start.length; i++) {
                int expectStart = i < m ? Ink.ATTACKER.rgb() : Ink.DEFENDER.rgb();
                assertEquals(expectStart, Fixtures.rgb(first, painter.centreX(start[i]), painter.centreY(start[i])),
                        "agent " + i + " at its start, " + cellSize + " px");
                int expectEnd = i >= m ? Ink.DEFENDER.rgb()
                        : result.arrivalStep()[i] > 0 ? Ink.CAPTURED.rgb() : Ink.ATTACKER.rgb();
                assertEquals(expectEnd, Fixtures.rgb(last, painter.centreX(end[i]), painter.centreY(end[i])),
                        "agent " + i + " at its final cell, " + cellSize + " px");
                if (start[i] != end[i]) {
                    moved++;
                    boolean startTakenAtEnd = false;
                    for (int e : end) {
                        startTakenAtEnd |= e == start[i];
                    }
                    if (!startTakenAtEnd) {
                        assertEquals(Ink.FREE.rgb(), Fixtures.rgb(last, painter.centreX(start[i]), painter.centreY(start[i])),
                                "agent " + i + "'s start is empty at the end, " + cellSize + " px");
                    }
                }
            }
            assertTrue(moved > 0);
            for (int a = 0; a < m; a++) {
                int t = scene.target(a);
                if (result.arrivalStep()[a] == 0 && !contains(end, t)) {
                    assertEquals(Ink.TARGET.rgb(), Fixtures.rgb(last, painter.centreX(t), painter.centreY(t)), "free target " + a);
                }
                assertEquals(Ink.TARGET.rgb(), Fixtures.rgb(first, painter.centreX(t), painter.centreY(t)), "target " + a + " at the start");
            }
        }
    }

    private static boolean contains(int[] cells, int c) {
        for (int x : cells) {
            if (x == c) {
                return true;
            }
        }
        return false;
    }

    @Test
    void writingTwiceGivesTheSameBytesAndEveryOtherDelayOrStepListOtherBytes() throws IOException {
        RunScene scene = RunScene.of(Fixtures.run(12));
        RunPainter painter = new RunPainter(scene, 8);
        byte[] a = gif(painter, scene.keptSteps(1), 100);
        byte[] b = gif(new RunPainter(RunScene.of(Fixtures.run(12)), 8), scene.keptSteps(1), 100);
        assertArrayEquals(a, b);
        assertNotEquals(-1, java.util.Arrays.mismatch(a, gif(painter, scene.keptSteps(1), 250)));
        assertNotEquals(-1, java.util.Arrays.mismatch(a, gif(painter, scene.keptSteps(2), 100)));
    }

    @Test
    void unchangedStepsStillGiveAFrame() throws IOException {
        RunScene scene = RunScene.of(Fixtures.run(6));
        RunPainter painter = new RunPainter(scene, 6);
        int[] steps = {3, 3, 3, 6};
        Fixtures.Gif gif = Fixtures.decode(gif(painter, steps, 50));
        assertEquals(4, gif.frames().size());
        for (int k = 0; k < steps.length; k++) {
            assertEquals(-1, Fixtures.firstDifference(painter.image(steps[k]), gif.frames().get(k)));
        }
    }

    @Test
    void badArgumentsAreRefused() {
        RunScene scene = RunScene.of(Fixtures.run(4));
        RunPainter painter = new RunPainter(scene, 6);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertThrows(IllegalArgumentException.class, () -> GifWriter.write(painter, new int[0], 100, out));
        assertThrows(IllegalArgumentException.class, () -> GifWriter.write(painter, new int[] {0, 5}, 100, out));
        assertThrows(IllegalArgumentException.class, () -> GifWriter.write(painter, new int[] {0}, 5, out));
        assertEquals(0, out.size());
    }
}
