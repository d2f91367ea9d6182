/**
 * The authors' 2017 prototype (github.com/czmarikaivanova/MALD at commit 9fd796d) reimplemented run for
 * run: {@link org.areaprotection.prototype.PrototypeRun} plays a run under its semantics (selected in
 * the library by {@code Simulation.semantics(Semantics.PROTOTYPE)}), and
 * {@link org.areaprotection.prototype.CrossCheckReport} compares runs with the prototype's own recorded
 * results. Everything else is package-private: the world and its shared generator ({@code Board},
 * {@code StaticGrid}, {@code JavaRandom}, {@code LcgIndex}), the agents ({@code Match}), the search
 * ({@code Search}) and the strategies ({@code SimpleAllocations}, {@code PathFrequency},
 * {@code SquareBottleneck}).
 *
 * <p>Exactness rests on reproducing every value the prototype draws from {@code java.util.Random}, in
 * order. The prototype shuffles every neighbour list of every BFS and A* on one map-wide generator; a
 * BFS over a component draws a fixed number of values whatever the order, so such draws are skipped by
 * count (O(log n) jumps of the generator) whenever no state in the range could make {@code nextInt(3)}
 * draw twice, and replayed one by one otherwise. The cross-check set in {@code scenarios/crosscheck}
 * guards it: RND and GRD equal the prototype in every round of every run.
 */
package org.areaprotection.prototype;
