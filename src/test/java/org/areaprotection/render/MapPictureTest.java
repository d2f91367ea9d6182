package org.areaprotection.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import org.areaprotection.grid.GridMap;
import org.areaprotection.grid.Rect;
import org.junit.jupiter.api.Test;

class MapPictureTest {
    private static final String[] ROWS = {
        "..TTW",
        "..@SW",
        ".....",
    };

    private static int cell(BufferedImage img, MapPicture p, int x, int y) {
        int s = p.scale();
        return img.getRGB(p.left() + x * s + s / 2, p.top() + y * s + s / 2) & 0xFFFFFF;
    }

    @Test
    void cellsTakeTheColourOfTheirTerrain() {
        GridMap map = GridMap.fromRows("t", ROWS);
        MapPicture p = MapPicture.of(map).scale(10).legend(false).terrain(String.join("", ROWS).toCharArray());
        BufferedImage img = p.image();
        assertEquals(MapPicture.FREE.getRGB() & 0xFFFFFF, cell(img, p, 0, 0));
        assertEquals(MapPicture.TREES.getRGB() & 0xFFFFFF, cell(img, p, 2, 0));
        assertEquals(MapPicture.WATER.getRGB() & 0xFFFFFF, cell(img, p, 4, 1));
        assertEquals(MapPicture.WALL.getRGB() & 0xFFFFFF, cell(img, p, 2, 1));
        assertEquals(MapPicture.SWAMP.getRGB() & 0xFFFFFF, cell(img, p, 3, 1));
        // without terrain: passable light, blocked dark
        MapPicture plain = MapPicture.of(map).scale(10).legend(false);
        BufferedImage flat = plain.image();
        assertEquals(MapPicture.WALL.getRGB() & 0xFFFFFF, cell(flat, plain, 2, 0));
        assertEquals(MapPicture.FREE.getRGB() & 0xFFFFFF, cell(flat, plain, 3, 1));
        assertEquals(5 * 10 + 16, flat.getWidth());
        assertEquals(3 * 10 + 16, flat.getHeight());
    }

    @Test
    void areasAreOutlinedInTheirTeamsColourAndTheSamePictureIsDrawnTwice() {
        GridMap map = GridMap.fromRows("t", ".....", ".....", ".....", ".....");
        MapPicture p = MapPicture.of(map).scale(12).legend(false)
                .area(MapPicture.Role.ATTACKERS, new Rect(0, 0, 1, 1))
                .area(MapPicture.Role.TARGETS, new Rect(3, 2, 4, 3))
                .faintArea(MapPicture.Role.TARGETS, new Rect(2, 2, 3, 3));
        BufferedImage img = p.image();
        assertEquals(MapPicture.Role.ATTACKERS.color().getRGB() & 0xFFFFFF, img.getRGB(p.left(), p.top()) & 0xFFFFFF);
        assertEquals(MapPicture.Role.TARGETS.color().getRGB() & 0xFFFFFF,
                img.getRGB(p.left() + 5 * 12 - 1, p.top() + 4 * 12 - 1) & 0xFFFFFF);
        // a cell outside every area keeps its colour
        assertEquals(MapPicture.FREE.getRGB() & 0xFFFFFF, cell(img, p, 4, 0));
        BufferedImage again = p.image();
        assertArrayEquals(img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth()),
                again.getRGB(0, 0, again.getWidth(), again.getHeight(), null, 0, again.getWidth()));
        assertThrows(IllegalArgumentException.class, () -> p.area(MapPicture.Role.DEFENDERS, new Rect(0, 0, 5, 0)));
    }

    @Test
    void automaticScaleKeepsThePictureNearSevenHundredPixels() {
        assertEquals(10, MapPicture.of(GridMap.fromRows("w", ".".repeat(71))).scale());
        assertEquals(1, MapPicture.of(GridMap.fromRows("w", ".".repeat(1000))).scale());
        assertEquals(12, MapPicture.of(GridMap.fromRows("w", ".")).scale());
    }
}
