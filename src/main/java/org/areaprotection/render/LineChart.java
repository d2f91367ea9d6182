package org.areaprotection.render;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * A line chart written as SVG text by hand (no library): one line with markers per series, an optional
 * band of plus or minus one error value, axes with round ticks, axis labels, a title and a legend.
 * Deterministic output: the same data give the same bytes.
 */
public final class LineChart {
    /** One line: {@code y[i]} at {@code x[i]}; {@code err} may be null (no band). */
    public record Series(String name, double[] x, double[] y, double[] err) {
        public Series {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(x, "x");
            Objects.requireNonNull(y, "y");
            if (x.length != y.length || (err != null && err.length != y.length)) {
                throw new IllegalArgumentException("series " + name + ": x, y and err differ in length");
            }
        }
    }

    // Okabe-Ito colours, distinguishable with common colour-vision deficiencies.
    private static final String[] COLOURS = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442"};
    private static final String[] DASHES = {"", "6,3", "2,3", "8,3,2,3", "", "6,3", "2,3", ""};

    private final String title;
    private final String xLabel;
    private final String yLabel;
    private final List<Series> series = new ArrayList<>();
    private double yMinFixed = Double.NaN;
    private double yMaxFixed = Double.NaN;
    private final int width = 720;
    private final int height = 440;

    public LineChart(String title, String xLabel, String yLabel) {
        this.title = Objects.requireNonNull(title, "title");
        this.xLabel = Objects.requireNonNull(xLabel, "xLabel");
        this.yLabel = Objects.requireNonNull(yLabel, "yLabel");
    }

    public LineChart add(Series s) {
        series.add(Objects.requireNonNull(s, "series"));
        return this;
    }

    /** Fixes the y range (e.g. 0..100 attackers) instead of fitting the data. */
    public LineChart yRange(double min, double max) {
        if (!(max > min)) {
            throw new IllegalArgumentException("empty y range " + min + ".." + max);
        }
        yMinFixed = min;
        yMaxFixed = max;
        return this;
    }

    public String toSvg() {
        double xMin = Double.POSITIVE_INFINITY;
        double xMax = Double.NEGATIVE_INFINITY;
        double yMin = Double.POSITIVE_INFINITY;
        double yMax = Double.NEGATIVE_INFINITY;
        for (Series s : series) {
            for (int i = 0; i < s.x().length; i++) {
                xMin = Math.min(xMin, s.x()[i]);
                xMax = Math.max(xMax, s.x()[i]);
                double e = s.err() == null ? 0 : s.err()[i];
                yMin = Math.min(yMin, s.y()[i] - e);
                yMax = Math.max(yMax, s.y()[i] + e);
            }
        }
        if (xMin > xMax) {
            xMin = 0;
            xMax = 1;
        }
        if (xMin == xMax) {
            xMax = xMin + 1;
        }
        if (!Double.isNaN(yMinFixed)) {
            yMin = yMinFixed;
            yMax = yMaxFixed;
        } else {
            yMin = Math.min(0, yMin);
            if (!(yMax > yMin)) {
                yMax = yMin + 1;
            }
        }
        double[] xt = ticks(xMin, xMax, 8);
        double[] yt = ticks(yMin, yMax, 6);
        if (Double.isNaN(yMinFixed)) {
            yMax = Math.max(yMax, yt[yt.length - 1]);
        }
        int left = 70;
        int right = 190;
        int top = 46;
        int bottom = 62;
        double pw = width - left - right;
        double ph = height - top - bottom;
        final double fxMin = xMin;
        final double fxSpan = xMax - xMin;
        final double fyMin = yMin;
        final double fySpan = yMax - yMin;
        java.util.function.DoubleUnaryOperator px = v -> left + (v - fxMin) / fxSpan * pw;
        java.util.function.DoubleUnaryOperator py = v -> top + ph - (v - fyMin) / fySpan * ph;

        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" font-family=\"Helvetica, Arial, sans-serif\">%n",
                width, height, width, height));
        sb.append(String.format(Locale.ROOT, "<rect width=\"%d\" height=\"%d\" fill=\"white\"/>%n", width, height));
        sb.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"26\" font-size=\"16\" font-weight=\"bold\">%s</text>%n", left, esc(title)));
        // grid and ticks
        for (double v : yt) {
            if (v < yMin - 1e-9 || v > yMax + 1e-9) {
                continue;
            }
            double y = py.applyAsDouble(v);
            sb.append(String.format(Locale.ROOT, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e0e0e0\"/>%n", left, y, left + pw, y));
            sb.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"%.1f\" font-size=\"12\" text-anchor=\"end\">%s</text>%n", left - 8, y + 4, num(v)));
        }
        for (double v : xt) {
            if (v < xMin - 1e-9 || v > xMax + 1e-9) {
                continue; // the x axis spans the data exactly
            }
            double x = px.applyAsDouble(v);
            sb.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#f0f0f0\"/>%n", x, top, x, top + ph));
            sb.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>%n", x, top + ph, x, top + ph + 5));
            sb.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" text-anchor=\"middle\">%s</text>%n", x, top + ph + 19, num(v)));
        }
        sb.append(String.format(Locale.ROOT, "<rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"black\"/>%n", left, top, pw, ph));
        sb.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%d\" font-size=\"13\" text-anchor=\"middle\">%s</text>%n", left + pw / 2, height - 16, esc(xLabel)));
        sb.append(String.format(Locale.ROOT, "<text transform=\"translate(18,%.1f) rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">%s</text>%n", top + ph / 2, esc(yLabel)));
        // series
        for (int k = 0; k < series.size(); k++) {
            Series s = series.get(k);
            String colour = COLOURS[k % COLOURS.length];
            if (s.err() != null && s.x().length > 1) {
                StringBuilder band = new StringBuilder();
                for (int i = 0; i < s.x().length; i++) {
                    band.append(String.format(Locale.ROOT, "%.1f,%.1f ", px.applyAsDouble(s.x()[i]), py.applyAsDouble(clamp(s.y()[i] + s.err()[i], yMin, yMax))));
                }
                for (int i = s.x().length - 1; i >= 0; i--) {
                    band.append(String.format(Locale.ROOT, "%.1f,%.1f ", px.applyAsDouble(s.x()[i]), py.applyAsDouble(clamp(s.y()[i] - s.err()[i], yMin, yMax))));
                }
                sb.append(String.format(Locale.ROOT, "<polygon points=\"%s\" fill=\"%s\" fill-opacity=\"0.12\" stroke=\"none\"/>%n", band.toString().trim(), colour));
            }
            StringBuilder pts = new StringBuilder();
            for (int i = 0; i < s.x().length; i++) {
                pts.append(String.format(Locale.ROOT, "%.1f,%.1f ", px.applyAsDouble(s.x()[i]), py.applyAsDouble(clamp(s.y()[i], yMin, yMax))));
            }
            String dash = DASHES[k % DASHES.length].isEmpty() ? "" : " stroke-dasharray=\"" + DASHES[k % DASHES.length] + "\"";
            sb.append(String.format(Locale.ROOT, "<polyline points=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"%s/>%n", pts.toString().trim(), colour, dash));
            if (s.x().length <= 40) {
                for (int i = 0; i < s.x().length; i++) {
                    sb.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>%n", px.applyAsDouble(s.x()[i]), py.applyAsDouble(clamp(s.y()[i], yMin, yMax)), colour));
                }
            }
            double ly = top + 12 + k * 22;
            double lx = left + pw + 18;
            sb.append(String.format(Locale.ROOT, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s/>%n", lx, ly, lx + 28, ly, colour, dash));
            sb.append(String.format(Locale.ROOT, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>%n", lx + 14, ly, colour));
            sb.append(String.format(Locale.ROOT, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">%s</text>%n", lx + 36, ly + 4, esc(s.name())));
        }
        sb.append("</svg>\n");
        return sb.toString();
    }

    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    /** Round tick values (1, 2 or 5 times a power of ten) covering [lo, hi]. */
    static double[] ticks(double lo, double hi, int target) {
        double span = hi - lo;
        double raw = span / Math.max(1, target);
        double mag = Math.pow(10, Math.floor(Math.log10(raw)));
        double step = mag;
        for (double m : new double[] {1, 2, 5, 10}) {
            if (raw <= m * mag) {
                step = m * mag;
                break;
            }
        }
        double start = Math.floor(lo / step) * step;
        double end = Math.ceil(hi / step) * step;
        int n = (int) Math.round((end - start) / step) + 1;
        double[] t = new double[n];
        for (int i = 0; i < n; i++) {
            t[i] = start + i * step;
        }
        return t;
    }

    private static String num(double v) {
        if (Math.abs(v - Math.rint(v)) < 1e-9) {
            return Long.toString(Math.round(v));
        }
        return String.format(Locale.ROOT, "%.2f", v).replaceAll("0+$", "");
    }

    private static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
