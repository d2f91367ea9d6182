package org.areaprotection.render;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import org.areaprotection.Params;
import org.areaprotection.grid.GridMap;
import org.areaprotection.sim.Instance;
import org.areaprotection.sim.RunResult;
import org.areaprotection.sim.Simulation;
import org.areaprotection.strategy.Strategies;
import org.w3c.dom.Node;

/** Shared material of the render tests: a small two-room map with doors, a recorded run, a GIF decoder. */
final class Fixtures {
    static final String[] ROWS = {
        "..........@.........",
        "..........@.........",
        "..........@.........",
        "....................",
        "..........@.........",
        "..........@.........",
        "@@@@@.@@@@@@@@@.@@@@",
        "....................",
        "....................",
        "....................",
    };

    private Fixtures() {
    }

    static GridMap map() {
        return GridMap.fromRows("rooms", ROWS);
    }

    /** The MovingAI file text of {@link #map()}. */
    static String mapFileText() {
        StringBuilder sb = new StringBuilder("type octile\nheight " + ROWS.length + "\nwidth " + ROWS[0].length() + "\nmap\n");
        for (String r : ROWS) {
            sb.append(r).append('\n');
        }
        return sb.toString();
    }

    /**
     * Four attackers in the top-left room, targets across the map, two defenders (greedy). Over 20 steps
     * two attackers arrive (at step 19) and two do not: the end differs from the start in every way a
     * picture shows.
     */
    static RunResult run(int steps) {
        GridMap map = map();
        int[] as = {map.cell(0, 0), map.cell(1, 0), map.cell(2, 0), map.cell(3, 1)};
        int[] at = {map.cell(18, 9), map.cell(15, 8), map.cell(12, 9), map.cell(18, 1)};
        int[] ds = {map.cell(0, 2), map.cell(1, 3)};
        Instance inst = new Instance(map, as, at, ds, steps);
        return new Simulation(inst, Strategies.create("greedy", Params.empty()), 1).recording(true).run();
    }

    /** One decoded GIF: the frames painted over each other as a viewer does, and each frame's delay. */
    record Gif(List<BufferedImage> frames, List<Integer> delaysCs, boolean loops, int width, int height) {
    }

    static Gif decode(byte[] gif) throws IOException {
        ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(gif))) {
            reader.setInput(in, false);
            int n = reader.getNumImages(true);
            IIOMetadataNode stream = (IIOMetadataNode) reader.getStreamMetadata().getAsTree("javax_imageio_gif_stream_1.0");
            IIOMetadataNode screen = find(stream, "LogicalScreenDescriptor");
            int w = Integer.parseInt(screen.getAttribute("logicalScreenWidth"));
            int h = Integer.parseInt(screen.getAttribute("logicalScreenHeight"));
            BufferedImage canvas = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            List<BufferedImage> frames = new ArrayList<>();
            List<Integer> delays = new ArrayList<>();
            boolean loops = false;
            for (int i = 0; i < n; i++) {
                BufferedImage f = reader.read(i);
                IIOMetadataNode meta = (IIOMetadataNode) reader.getImageMetadata(i).getAsTree("javax_imageio_gif_image_1.0");
                IIOMetadataNode desc = find(meta, "ImageDescriptor");
                IIOMetadataNode gce = find(meta, "GraphicControlExtension");
                IIOMetadataNode app = find(meta, "ApplicationExtension");
                if (app != null && "NETSCAPE".equals(app.getAttribute("applicationID"))) {
                    byte[] data = (byte[]) app.getUserObject();
                    loops = data.length == 3 && data[0] == 1 && data[1] == 0 && data[2] == 0;
                }
                int left = Integer.parseInt(desc.getAttribute("imageLeftPosition"));
                int top = Integer.parseInt(desc.getAttribute("imageTopPosition"));
                boolean transparent = "TRUE".equals(gce.getAttribute("transparentColorFlag"));
                int tIndex = Integer.parseInt(gce.getAttribute("transparentColorIndex"));
                delays.add(Integer.parseInt(gce.getAttribute("delayTime")));
                if (!"doNotDispose".equals(gce.getAttribute("disposalMethod"))) {
                    throw new AssertionError("frame " + i + " disposal " + gce.getAttribute("disposalMethod"));
                }
                for (int y = 0; y < f.getHeight(); y++) {
                    for (int x = 0; x < f.getWidth(); x++) {
                        int index = f.getRaster().getSample(x, y, 0);
                        if (transparent && index == tIndex) {
                            continue;
                        }
                        canvas.setRGB(left + x, top + y, f.getRGB(x, y));
                    }
                }
                BufferedImage copy = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
                copy.setData(canvas.getData());
                frames.add(copy);
            }
            return new Gif(frames, delays, loops, w, h);
        } finally {
            reader.dispose();
        }
    }

    private static IIOMetadataNode find(Node root, String name) {
        for (Node c = root.getFirstChild(); c != null; c = c.getNextSibling()) {
            if (c.getNodeName().equals(name)) {
                return (IIOMetadataNode) c;
            }
            IIOMetadataNode deeper = find(c, name);
            if (deeper != null) {
                return deeper;
            }
        }
        return null;
    }

    /** RGB (0xRRGGBB) of a pixel. */
    static int rgb(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) & 0xFFFFFF;
    }

    /** Index of the first pixel where the two pictures differ, or -1. */
    static int firstDifference(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            return 0;
        }
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                if ((a.getRGB(x, y) & 0xFFFFFF) != (b.getRGB(x, y) & 0xFFFFFF)) {
                    return y * a.getWidth() + x;
                }
            }
        }
        return -1;
    }
}
