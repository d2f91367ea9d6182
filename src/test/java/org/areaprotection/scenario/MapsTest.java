package org.areaprotection.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.areaprotection.grid.DistanceFields;
import org.areaprotection.grid.GridMap;
import org.junit.jupiter.api.Test;

/** The committed maps are what {@link MapMaker} makes, the crops are cut out unchanged, all are connected. */
class MapsTest {
    private static final Path MAPS = Path.of("maps");

    @Test
    void committedMapsAreTheGeneratorsOutput() throws IOException {
        List<String[]> made = MapMaker.all(MAPS.resolve("movingai"));
        assertEquals(5, made.size());
        for (String[] m : made) {
            assertEquals(m[1], Files.readString(MAPS.resolve(m[0]), StandardCharsets.ISO_8859_1),
                    m[0] + " differs from MapMaker's output: regenerate with MapMaker.main or commit the drawing change");
        }
    }

    @Test
    void cropsAreWindowsOfTheMovingAiFilesCharacterForCharacter() throws IOException {
        for (MapMaker.Crop c : MapMaker.CROPS) {
            List<String> whole = Files.readAllLines(MAPS.resolve("movingai").resolve(c.source()), StandardCharsets.ISO_8859_1);
            if (c.scale() != 100) { // a reduced crop is a window of the reduced map
                List<String> reduced = new java.util.ArrayList<>(whole.subList(0, 4));
                reduced.addAll(List.of(MapWindow.reducedRows(org.areaprotection.grid.GridMap.load(MAPS.resolve("movingai").resolve(c.source())),
                        c.scale())));
                whole = reduced;
            }
            List<String> crop = Files.readAllLines(MAPS.resolve(c.name() + ".map"), StandardCharsets.ISO_8859_1);
            assertEquals(List.of("type octile", "height " + c.height(), "width " + c.width(), "map"), crop.subList(0, 4));
            assertEquals(4 + c.height(), crop.size());
            int closed = 0;
            for (int y = 0; y < c.height(); y++) {
                for (int x = 0; x < c.width(); x++) {
                    // the orientation as calibrate's windows use it: cell (x, y) shows (u, v) of the unturned crop
                    int uv = c.transform() == 0 ? y * c.width() + x : MapWindow.source(x, y, c.width(), c.transform());
                    char source = whole.get(4 + c.y0() + uv / c.width()).charAt(c.x0() + uv % c.width());
                    char drawn = crop.get(4 + y).charAt(x);
                    if (c.closePockets() && source == '.' && drawn != '.') {
                        closed++; // a pocket's cell, blocked (that every map is one component is checked by its own test)
                        continue;
                    }
                    assertEquals(source, drawn, c.name() + " cell " + x + "," + y);
                }
            }
            // closing pockets blocks a few stray cells, never a region: the window stays the window
            assertTrue(closed * 50 <= c.width() * c.height(), c.name() + ": " + closed + " cells closed");
        }
    }

    @Test
    void wholeMovingAiFilesAreUnmodifiedCopies() throws IOException, NoSuchAlgorithmException {
        // full SHA-256 of the hog2 files, as the provenance table states them
        assertEquals("687b8df96b8e63f4854384d697afae906ec2b86c7ada8a73d1d123dc334296dd", sha256(MAPS.resolve("movingai/darkforest.map")));
        assertEquals("e07dd52189e51853b51791f7e51252ad76494843bc7d83e88046c77371662696", sha256(MAPS.resolve("movingai/mysticisles.map")));
    }

    /** Every file of maps/movingai/ has a row in its PROVENANCE.md with the right SHA-256, and every row a file. */
    @Test
    void everyMovingAiFileIsListedInItsProvenanceWithItsHash() throws IOException, NoSuchAlgorithmException {
        Path folder = MAPS.resolve("movingai");
        Map<String, String> listed = new TreeMap<>();
        for (String line : Files.readAllLines(folder.resolve("PROVENANCE.md"))) {
            String[] cells = line.split("\\|");
            if (cells.length > 6 && cells[1].strip().matches("[\\w.-]+\\.(map|scen)")) {
                listed.put(cells[1].strip(), cells[6].strip());
            }
        }
        Set<String> present = new TreeSet<>();
        try (Stream<Path> files = Files.list(folder)) {
            files.map(f -> f.getFileName().toString()).filter(n -> !n.equals("PROVENANCE.md")).forEach(present::add);
        }
        assertEquals(present, listed.keySet(), "files in maps/movingai/ against the rows of its PROVENANCE.md");
        for (Map.Entry<String, String> e : listed.entrySet()) {
            assertEquals(e.getValue(), sha256(folder.resolve(e.getKey())), e.getKey());
        }
    }

    @Test
    void everyMapIsOneConnectedComponent() {
        for (String name : List.of("empty", "orthogonal-rooms", "ruins", "waterfront", "dark-forest")) {
            GridMap map = GridMap.load(MAPS.resolve(name + ".map"));
            int first = -1;
            for (int c = 0; c < map.cells() && first < 0; c++) {
                first = map.isPassable(c) ? c : -1;
            }
            int[] dist = DistanceFields.bfs(map, first, new int[map.cells()], new int[map.cells()]);
            int reached = 0;
            for (int d : dist) {
                reached += d != DistanceFields.UNREACHABLE ? 1 : 0;
            }
            assertEquals(map.freeCells(), reached, name + ": free cells outside the main component");
        }
        assertEquals(150 * 50, GridMap.load(MAPS.resolve("empty.map")).freeCells());
    }

    @Test
    void houseWallsAreStraightPiecesAndRuinsAreTheSameHouseDamaged() {
        GridMap rooms = GridMap.parse("rooms", MapMaker.orthogonalRooms());
        GridMap ruins = GridMap.parse("ruins", MapMaker.ruins());
        assertEquals(71, rooms.width());
        assertEquals(61, rooms.height());
        int changed = 0;
        for (int c = 0; c < rooms.cells(); c++) {
            changed += rooms.isPassable(c) != ruins.isPassable(c) ? 1 : 0;
            // orthogonal rooms: no wall cell is only diagonally attached (every wall piece is straight)
            if (!rooms.isPassable(c)) {
                int x = rooms.x(c);
                int y = rooms.y(c);
                boolean horizontal = !rooms.isPassable(x - 1, y) && rooms.inside(x - 1, y) || !rooms.isPassable(x + 1, y) && rooms.inside(x + 1, y);
                boolean vertical = !rooms.isPassable(x, y - 1) && rooms.inside(x, y - 1) || !rooms.isPassable(x, y + 1) && rooms.inside(x, y + 1);
                assertTrue(horizontal || vertical, "lone wall cell at " + rooms.format(c));
            }
        }
        assertTrue(changed > 100, "ruins differ from the house in " + changed + " cells");
    }

    private static String sha256(Path p) throws IOException, NoSuchAlgorithmException {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(p)));
    }
}
