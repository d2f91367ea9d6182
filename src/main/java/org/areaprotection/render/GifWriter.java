package org.areaprotection.render;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.awt.image.IndexColorModel;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Objects;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOInvalidTreeException;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;
import javax.imageio.stream.MemoryCacheImageOutputStream;
import org.areaprotection.AtomicFile;

/**
 * Writes an animated, endlessly looping GIF of a run with the JDK's ImageIO GIF writer: one frame per
 * kept step ({@link RunScene#keptSteps}), each the picture {@link RunPainter} draws after that step.
 *
 * <p>To keep files small the first frame is the whole picture and every later frame only the rectangle
 * that changed since the previous one, with unchanged pixels inside it transparent (disposal "do not
 * dispose", so a viewer paints each frame over the last). Decoding frame k and painting it over frames
 * 0..k-1 at its offset gives exactly {@code painter.image(steps[k])}.
 *
 * <p>Delays: every frame shows for {@code delayMs}, except that the first and the last are held at
 * least one and two seconds. The output is a pure function of the painter, the steps and the delay.
 */
public final class GifWriter {
    /** Default time per frame. */
    public static final int DEFAULT_DELAY_MS = 100;
    private static final int FIRST_HOLD_CS = 100;
    private static final int LAST_HOLD_CS = 200;
    private static final String FORMAT = "javax_imageio_gif_image_1.0";
    private static final String STREAM_FORMAT = "javax_imageio_gif_stream_1.0";

    /** The palette with {@link Ink#TRANSPARENT} transparent, for the frames after the first. */
    private static final IndexColorModel DELTA_PALETTE = deltaPalette();

    private static IndexColorModel deltaPalette() {
        IndexColorModel p = RunPainter.palette();
        int n = p.getMapSize();
        byte[] r = new byte[n];
        byte[] g = new byte[n];
        byte[] b = new byte[n];
        p.getReds(r);
        p.getGreens(g);
        p.getBlues(b);
        return new IndexColorModel(4, n, r, g, b, Ink.TRANSPARENT.ordinal());
    }

    private GifWriter() {
    }

    /**
     * Writes the animation to a file atomically (temporary file, then rename).
     *
     * @throws org.areaprotection.InputException if the file cannot be written
     */
    public static void write(RunPainter painter, int[] steps, int delayMs, Path file) {
        Objects.requireNonNull(file, "file");
        check(painter, steps, delayMs);
        AtomicFile.write(file, out -> write(painter, steps, delayMs, out));
    }

    /**
     * Writes the animation to a stream (not closed).
     *
     * @param steps   the steps to show, in order (usually {@code scene.keptSteps(every)}); at least one
     * @param delayMs time per frame in milliseconds, 10..65,000 (GIF counts hundredths of a second)
     * @throws IllegalArgumentException for an empty or out-of-range step list or a bad delay
     */
    public static void write(RunPainter painter, int[] steps, int delayMs, OutputStream out) throws IOException {
        Objects.requireNonNull(out, "out");
        check(painter, steps, delayMs);
        int delayCs = Math.max(1, Math.round(delayMs / 10f));
        Iterator<ImageWriter> writers = ImageIO.getImageWritersByFormatName("gif");
        if (!writers.hasNext()) {
            throw new IOException("no GIF writer in this JDK");
        }
        ImageWriter writer = writers.next();
        int w = painter.width();
        int h = painter.height();
        byte transparent = Ink.TRANSPARENT.index();
        byte[] cur = new byte[w * h];
        byte[] prev = new byte[w * h];
        // A memory cache (no temporary file); closing it flushes but leaves the caller's stream open.
        try (ImageOutputStream ios = new MemoryCacheImageOutputStream(out)) {
            writer.setOutput(ios);
            ImageWriteParam param = writer.getDefaultWriteParam();
            writer.prepareWriteSequence(streamMetadata(writer, param, w, h));
            for (int k = 0; k < steps.length; k++) {
                painter.paint(steps[k], cur);
                int delay = delayCs;
                if (k == 0) {
                    delay = Math.max(delay, FIRST_HOLD_CS);
                }
                if (k == steps.length - 1) {
                    delay = Math.max(delay, LAST_HOLD_CS);
                }
                BufferedImage frame;
                int left = 0;
                int top = 0;
                boolean useTransparency = k > 0;
                if (k == 0) {
                    frame = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_INDEXED, RunPainter.palette());
                    System.arraycopy(cur, 0, ((DataBufferByte) frame.getRaster().getDataBuffer()).getData(), 0, cur.length);
                } else {
                    int[] box = changedBox(prev, cur, w, h);
                    if (box == null) {
                        box = new int[] {0, 0, 0, 0}; // nothing changed: one transparent pixel keeps the frame count
                    }
                    left = box[0];
                    top = box[1];
                    int bw = box[2] - box[0] + 1;
                    int bh = box[3] - box[1] + 1;
                    frame = new BufferedImage(bw, bh, BufferedImage.TYPE_BYTE_INDEXED, DELTA_PALETTE);
                    byte[] sub = ((DataBufferByte) frame.getRaster().getDataBuffer()).getData();
                    for (int y = 0; y < bh; y++) {
                        int src = (top + y) * w + left;
                        int dst = y * bw;
                        for (int x = 0; x < bw; x++) {
                            byte v = cur[src + x];
                            sub[dst + x] = v == prev[src + x] ? transparent : v;
                        }
                    }
                }
                IIOMetadata meta = writer.getDefaultImageMetadata(new ImageTypeSpecifier(frame), param);
                configure(meta, left, top, frame.getWidth(), frame.getHeight(), delay, useTransparency, k == 0);
                writer.writeToSequence(new IIOImage(frame, null, meta), param);
                byte[] t = prev;
                prev = cur;
                cur = t;
            }
            writer.endWriteSequence();
        } finally {
            writer.dispose();
        }
        out.flush();
    }

    private static void check(RunPainter painter, int[] steps, int delayMs) {
        Objects.requireNonNull(painter, "painter");
        Objects.requireNonNull(steps, "steps");
        if (steps.length == 0) {
            throw new IllegalArgumentException("no steps to animate");
        }
        for (int s : steps) {
            painter.scene().checkStep(s);
        }
        if (delayMs < 10 || delayMs > 65_000) {
            throw new IllegalArgumentException("delay " + delayMs + " ms is outside 10..65000");
        }
    }

    /** {x0, y0, x1, y1} (inclusive) of the pixels that differ, or null when none do. */
    private static int[] changedBox(byte[] a, byte[] b, int w, int h) {
        int x0 = w;
        int y0 = -1;
        int x1 = -1;
        int y1 = -1;
        for (int y = 0; y < h; y++) {
            int row = y * w;
            int first = -1;
            for (int x = 0; x < w; x++) {
                if (a[row + x] != b[row + x]) {
                    first = x;
                    break;
                }
            }
            if (first < 0) {
                continue;
            }
            int last = first;
            for (int x = w - 1; x > first; x--) {
                if (a[row + x] != b[row + x]) {
                    last = x;
                    break;
                }
            }
            if (y0 < 0) {
                y0 = y;
            }
            y1 = y;
            x0 = Math.min(x0, first);
            x1 = Math.max(x1, last);
        }
        return y0 < 0 ? null : new int[] {x0, y0, x1, y1};
    }

    private static void configure(IIOMetadata meta, int left, int top, int w, int h, int delayCs, boolean transparency,
            boolean first) throws IIOInvalidTreeException {
        IIOMetadataNode root = (IIOMetadataNode) meta.getAsTree(FORMAT);
        IIOMetadataNode desc = child(root, "ImageDescriptor");
        desc.setAttribute("imageLeftPosition", Integer.toString(left));
        desc.setAttribute("imageTopPosition", Integer.toString(top));
        desc.setAttribute("imageWidth", Integer.toString(w));
        desc.setAttribute("imageHeight", Integer.toString(h));
        desc.setAttribute("interlaceFlag", "FALSE");
        // every frame uses the global colour table (the palette), so no frame carries its own
        for (int i = root.getLength() - 1; i >= 0; i--) {
            if (root.item(i).getNodeName().equals("LocalColorTable")) {
                root.removeChild(root.item(i));
            }
        }
        IIOMetadataNode gce = child(root, "GraphicControlExtension");
        gce.setAttribute("disposalMethod", "doNotDispose");
        gce.setAttribute("userInputFlag", "FALSE");
        gce.setAttribute("transparentColorFlag", transparency ? "TRUE" : "FALSE");
        gce.setAttribute("transparentColorIndex", Integer.toString(Ink.TRANSPARENT.ordinal()));
        gce.setAttribute("delayTime", Integer.toString(delayCs));
        if (first) {
            IIOMetadataNode apps = child(root, "ApplicationExtensions");
            IIOMetadataNode app = new IIOMetadataNode("ApplicationExtension");
            app.setAttribute("applicationID", "NETSCAPE");
            app.setAttribute("authenticationCode", "2.0");
            app.setUserObject(new byte[] {1, 0, 0}); // sub-block 1: loop count 0 = forever
            apps.appendChild(app);
        }
        meta.setFromTree(FORMAT, root);
    }

    /** The logical screen (the whole picture) and the palette as the global colour table. */
    private static IIOMetadata streamMetadata(ImageWriter writer, ImageWriteParam param, int w, int h)
            throws IIOInvalidTreeException {
        IIOMetadata meta = writer.getDefaultStreamMetadata(param);
        IIOMetadataNode root = (IIOMetadataNode) meta.getAsTree(STREAM_FORMAT);
        IIOMetadataNode screen = child(root, "LogicalScreenDescriptor");
        screen.setAttribute("logicalScreenWidth", Integer.toString(w));
        screen.setAttribute("logicalScreenHeight", Integer.toString(h));
        screen.setAttribute("colorResolution", "8");
        screen.setAttribute("pixelAspectRatio", "0");
        IIOMetadataNode old = child(root, "GlobalColorTable");
        root.removeChild(old);
        IIOMetadataNode table = new IIOMetadataNode("GlobalColorTable");
        Ink[] inks = Ink.values();
        table.setAttribute("sizeOfGlobalColorTable", Integer.toString(inks.length));
        table.setAttribute("backgroundColorIndex", Integer.toString(Ink.FREE.ordinal()));
        table.setAttribute("sortFlag", "FALSE");
        for (Ink ink : inks) {
            IIOMetadataNode e = new IIOMetadataNode("ColorTableEntry");
            e.setAttribute("index", Integer.toString(ink.ordinal()));
            e.setAttribute("red", Integer.toString((ink.rgb() >> 16) & 0xFF));
            e.setAttribute("green", Integer.toString((ink.rgb() >> 8) & 0xFF));
            e.setAttribute("blue", Integer.toString(ink.rgb() & 0xFF));
            table.appendChild(e);
        }
        root.appendChild(table);
        meta.setFromTree(STREAM_FORMAT, root);
        return meta;
    }

    private static IIOMetadataNode child(IIOMetadataNode root, String name) {
        for (int i = 0; i < root.getLength(); i++) {
            if (root.item(i).getNodeName().equalsIgnoreCase(name)) {
                return (IIOMetadataNode) root.item(i);
            }
        }
        IIOMetadataNode n = new IIOMetadataNode(name);
        root.appendChild(n);
        return n;
    }
}
