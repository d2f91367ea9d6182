package org.areaprotection.sim;

/**
 * The whole course of a run: the configuration at the start and after every phase. Frame 0 is the
 * start, frame 2t-1 follows the attackers' phase of step t and frame 2t the defenders' phase (the lines
 * of a plan file, docs/model.md §7). Stored flat, {@code frames * agents} ints.
 */
public final class Trajectory {
    private final int agents;
    private final int attackers;
    private int[] cells;
    private int frames;

    public Trajectory(int attackers, int agents, int expectedFrames) {
        if (attackers < 0 || agents < attackers) {
            throw new IllegalArgumentException("bad team sizes " + attackers + " of " + agents);
        }
        this.attackers = attackers;
        this.agents = agents;
        this.cells = new int[Math.max(1, expectedFrames) * Math.max(1, agents)];
    }

    /**
     * A trajectory of the given frames (copied), each with one cell per agent: for drawing and checking
     * runs made elsewhere. Nothing is checked against a map; see {@link RunValidator#check}.
     *
     * @throws IllegalArgumentException on bad team sizes or a frame of the wrong length
     */
    public static Trajectory of(int attackers, int agents, int[]... frames) {
        Trajectory t = new Trajectory(attackers, agents, frames.length);
        for (int[] f : frames) {
            if (f.length != agents) {
                throw new IllegalArgumentException("frame has " + f.length + " cells for " + agents + " agents");
            }
            t.add(f);
        }
        return t;
    }

    /** Appends a frame: {@code cells[i]} is agent i's cell. For the simulation and plan files only. */
    void add(int[] frame) {
        if (frame.length < agents) {
            throw new IllegalArgumentException("frame has " + frame.length + " cells for " + agents + " agents");
        }
        if ((frames + 1) * agents > cells.length) {
            cells = java.util.Arrays.copyOf(cells, Math.max(cells.length * 2, (frames + 1) * agents));
        }
        System.arraycopy(frame, 0, cells, frames * agents, agents);
        frames++;
    }

    public int frames() {
        return frames;
    }

    public int agents() {
        return agents;
    }

    public int attackers() {
        return attackers;
    }

    /** Number of whole steps recorded: (frames - 1) / 2. */
    public int steps() {
        return Math.max(0, (frames - 1) / 2);
    }

    public int cell(int frame, int agent) {
        if (frame < 0 || frame >= frames || agent < 0 || agent >= agents) {
            throw new IndexOutOfBoundsException("frame " + frame + ", agent " + agent);
        }
        return cells[frame * agents + agent];
    }

    /** A copy of one frame. */
    public int[] frame(int frame) {
        if (frame < 0 || frame >= frames) {
            throw new IndexOutOfBoundsException("frame " + frame + " of " + frames);
        }
        return java.util.Arrays.copyOfRange(cells, frame * agents, (frame + 1) * agents);
    }

    /** The frame after the defenders' phase of step t (t = 0: the start). */
    public int frameAfterStep(int step) {
        return 2 * step;
    }
}
