package org.areaprotection.grid;

import java.lang.ref.SoftReference;
import java.util.Objects;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedDeque;
import java.util.function.Supplier;

/**
 * Reusable scratch objects sized to one map, such as a run's per-cell arrays, so that a run on a large
 * map does not allocate and zero O(cells) memory: on a 1024 x 1024 map one run's arrays are about 50 MB,
 * which costs more than a short run's moves.
 *
 * <p>A caller {@link #take takes} an object of its own type (made fresh when none is free), uses it for
 * one run, restores it to the state its type documents as idle, and {@link #give gives} it back. Objects
 * are held softly while idle, so the JVM may reclaim them under memory pressure. Thread-safe: concurrent
 * runs on one map each take their own object. Nothing in a result may depend on whether an object was
 * fresh or reused; the owning types guarantee that (stamps that only grow, cells reset on return).
 */
public final class ScratchPool {
    private final ConcurrentHashMap<Class<?>, ConcurrentLinkedDeque<SoftReference<Object>>> idle = new ConcurrentHashMap<>();

    ScratchPool() {
    }

    /**
     * An idle object of {@code type}, or a new one from {@code make} when none is held.
     *
     * @throws NullPointerException if an argument is null or {@code make} returns null
     */
    public <T> T take(Class<T> type, Supplier<? extends T> make) {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(make, "make");
        ConcurrentLinkedDeque<SoftReference<Object>> free = idle.get(type);
        if (free != null) {
            SoftReference<Object> ref;
            while ((ref = free.pollFirst()) != null) {
                Object o = ref.get();
                if (o != null) {
                    return type.cast(o);
                }
            }
        }
        return Objects.requireNonNull(make.get(), "make returned null");
    }

    /** Returns an object, restored to its idle state, for later runs on this map. */
    public void give(Object scratch) {
        Objects.requireNonNull(scratch, "scratch");
        idle.computeIfAbsent(scratch.getClass(), k -> new ConcurrentLinkedDeque<>()).addFirst(new SoftReference<>(scratch));
    }
}
