package org.areaprotection.attack;

import java.util.List;

/** Today's attackers: each walks to the target the instance gives it, never re-planning. */
final class FixedAttack implements AttackerStrategy {
    static final String NAME = "fixed";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public boolean replans() {
        return false;
    }

    @Override
    public List<String> explanation() {
        return List.of("fixed: every attacker keeps the target the instance gave it");
    }
}
