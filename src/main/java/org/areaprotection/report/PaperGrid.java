package org.areaprotection.report;

import java.util.ArrayList;
import java.util.List;

/**
 * The cells of the paper's matrix experiment (its Tables 1-4): four maps, two placements, three ratios
 * of defenders to attackers. The one list the reproduction, its findings and the side-by-side of the two
 * semantics walk, always in this order: map outermost, then placement, then ratio.
 */
final class PaperGrid {
    static final List<String> MAPS = List.of("orthogonal-rooms", "ruins", "waterfront", "dark-forest");
    static final List<String> PLACEMENTS = List.of("overlap", "separated");
    static final List<String> RATIOS = List.of("1:1", "1:2", "1:10");

    /** One cell of the matrix. */
    record Cell(String map, String placement, String ratio) {
    }

    /** Every cell of the matrix. */
    static final List<Cell> CELLS = cells(MAPS);

    private PaperGrid() {
    }

    /** The cells of the given maps, in the grid's order. */
    static List<Cell> cells(List<String> maps) {
        List<Cell> out = new ArrayList<>();
        for (String map : maps) {
            for (String p : PLACEMENTS) {
                for (String r : RATIOS) {
                    out.add(new Cell(map, p, r));
                }
            }
        }
        return List.copyOf(out);
    }
}
