package org.areaprotection.grid;

import java.util.List;

/**
 * One map file format. {@link GridMap#load} reads a file's lines once and gives them to the first
 * format in {@link #FORMATS} that recognises them, so a new format is one implementation and one entry
 * here; everything that loads maps (instances, scenarios, pictures) then reads it.
 */
interface MapReader {
    /** The known formats, most specific first; MovingAI, which takes any lines, is last. */
    List<MapReader> FORMATS = List.of(new PrototypeGrid(), new MapFormat());

    /** Whether the lines are in this format (cheap: a look at a few lines). */
    boolean reads(List<String> lines);

    /**
     * The map the lines describe, with each cell's character kept as its terrain.
     *
     * @param file the file in messages
     * @param name the map's name
     * @throws org.areaprotection.InputException naming file, line and column of the first problem
     */
    GridMap read(String file, String name, List<String> lines);
}
