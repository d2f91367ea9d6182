/**
 * Concrete instances as files: this project's own instance format ({@link org.areaprotection.instance.InstanceFile}),
 * import of MovingAI {@code .scen} scenarios ({@link org.areaprotection.instance.ScenFile}) and of the 2017
 * prototype's {@code Agents:} block ({@link org.areaprotection.instance.PrototypeFile}), and a builder for
 * instances in code ({@link org.areaprotection.instance.InstanceBuilder}).
 *
 * <p>Every loader reports bad input as one {@link org.areaprotection.InputException} naming file, line and
 * column; the rules of docs/model.md §2 (distinct passable starts, distinct targets, no start on a target) are
 * checked against the line each agent came from. Coordinates are always x = column, y = row, (0,0) the
 * top-left corner, except in the prototype's block, which is row first (and converted on reading).
 */
package org.areaprotection.instance;
