package org.areaprotection.move;

/** The two teams. Agent ids are attackers {@code 0..m-1}, then defenders {@code m..m+n-1}. */
public enum Team {
    ATTACKERS,
    DEFENDERS;

    public Team opponent() {
        return this == ATTACKERS ? DEFENDERS : ATTACKERS;
    }
}
