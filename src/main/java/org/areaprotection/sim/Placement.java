package org.areaprotection.sim;

import java.util.Objects;
import org.areaprotection.grid.Rect;

/**
 * Where agents are drawn (docs/model.md §6): the attackers' start rectangle, the defenders' start rectangle and
 * the target rectangle. In the paper's <em>overlap</em> placement the two start rectangles are equal;
 * in <em>separated</em> they are disjoint.
 */
public record Placement(Rect attackers, Rect defenders, Rect targets) {
    public Placement {
        Objects.requireNonNull(attackers, "attackers");
        Objects.requireNonNull(defenders, "defenders");
        Objects.requireNonNull(targets, "targets");
    }
}
