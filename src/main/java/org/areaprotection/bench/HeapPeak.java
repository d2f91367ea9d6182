package org.areaprotection.bench;

import com.sun.management.GarbageCollectionNotificationInfo;
import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.lang.management.MemoryUsage;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;
import javax.management.Notification;
import javax.management.NotificationEmitter;
import javax.management.NotificationListener;
import javax.management.openmbean.CompositeData;

/**
 * The peak heap occupancy over a stretch of work, as the bench tables report it.
 *
 * <p>Why not the heap pools' own peaks: each pool (eden, survivor, old) keeps its peak separately, and
 * the pools peak at different moments (eden just before each young collection, the old generation late
 * in the run), so their sum overstates the heap's peak, beyond the heap's maximum size even (a run under
 * {@code -Xmx1g} was once reported at 1,177 MB). The heap's occupancy only grows between collections,
 * so its peak is met just before one, or at the end: this class listens to the collectors' reports and
 * keeps the largest heap occupancy before a collection, and compares it with the occupancy when read.
 * Reports arrive on a JMX thread, so {@link #bytes()} waits (up to a second) until it has heard as many
 * collections as the collectors have counted.
 *
 * <p>Use: {@code try (HeapPeak peak = HeapPeak.start()) { work(); long b = peak.bytes(); }}. Not for hot
 * paths; one instance per measured stretch. {@link #column} prints both figures the way the tables show them.
 */
final class HeapPeak implements AutoCloseable {
    private final Set<String> heapPools;
    private final List<NotificationEmitter> emitters = new ArrayList<>();
    private final NotificationListener listener = this::heard;
    /** Collections counted by the collectors, and heard here, when the stretch started. */
    private long collectionsAtStart;
    private long heardAtStart;
    private long heardCollections;
    private long peakBeforeCollection;
    private long peakAfterCollection;

    private HeapPeak() {
        heapPools = ManagementFactory.getMemoryPoolMXBeans().stream().filter(p -> p.getType() == MemoryType.HEAP)
                .map(MemoryPoolMXBean::getName).collect(Collectors.toUnmodifiableSet());
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            if (gc instanceof NotificationEmitter emitter) {
                emitter.addNotificationListener(listener, null, null);
                emitters.add(emitter);
            }
        }
    }

    /**
     * Starts listening, collects garbage (so that the stretch starts from the live heap) and waits for that
     * collection's report, which must not count as the stretch's.
     */
    static HeapPeak start() {
        HeapPeak peak = new HeapPeak();
        long before;
        long heardBefore;
        synchronized (peak) {
            before = collections();
            heardBefore = peak.heardCollections;
        }
        System.gc();
        synchronized (peak) {
            peak.awaitReports(before, heardBefore);
            peak.collectionsAtStart = collections();
            peak.heardAtStart = peak.heardCollections;
            peak.peakBeforeCollection = 0;
            peak.peakAfterCollection = 0;
        }
        return peak;
    }

    /** Waits up to a second until this listener has heard {@code collections() - since} reports beyond {@code heardSince}. */
    private void awaitReports(long since, long heardSince) {
        long deadline = System.nanoTime() + 1_000_000_000L;
        while (heardCollections - heardSince < collections() - since && System.nanoTime() < deadline) {
            try {
                wait(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /**
     * The largest heap occupancy seen since {@link #start()}, in bytes: before any collection heard, or now
     * if larger. Waits up to a second for reports of collections not yet delivered.
     */
    long bytes() {
        synchronized (this) {
            awaitReports(collectionsAtStart, heardAtStart);
            return Math.max(peakBeforeCollection, ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed());
        }
    }

    /**
     * The most heap in use after a collection since {@link #start()}, in bytes: what the work kept, garbage
     * aside (an upper bound of its live data at that moment). With no collection in the stretch, the heap in
     * use now, garbage included. Waits like {@link #bytes()}. Under {@code -Xmx} the peak of {@link #bytes()}
     * comes near the limit whenever garbage builds up, so this is the figure that says how much a run needs.
     */
    long keptBytes() {
        synchronized (this) {
            awaitReports(collectionsAtStart, heardAtStart);
            return heardCollections > heardAtStart ? peakAfterCollection
                    : ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
        }
    }

    /** The two figures as a table cell: "in use / kept", in MB; the header to go with it is {@link #HEADER}. */
    String column() {
        return (bytes() >> 20) + " / " + (keptBytes() >> 20) + " MB";
    }

    /** The tables' header of {@link #column()}. */
    static final String HEADER = "peak heap (in use / kept after a collection)";

    @Override
    public void close() {
        for (NotificationEmitter emitter : emitters) {
            try {
                emitter.removeNotificationListener(listener);
            } catch (javax.management.ListenerNotFoundException e) {
                // already gone: nothing to remove
            }
        }
    }

    private synchronized void heard(Notification n, Object handback) {
        if (!GarbageCollectionNotificationInfo.GARBAGE_COLLECTION_NOTIFICATION.equals(n.getType())) {
            return;
        }
        GarbageCollectionNotificationInfo info = GarbageCollectionNotificationInfo.from((CompositeData) n.getUserData());
        peakBeforeCollection = Math.max(peakBeforeCollection, heapUsed(info.getGcInfo().getMemoryUsageBeforeGc()));
        peakAfterCollection = Math.max(peakAfterCollection, heapUsed(info.getGcInfo().getMemoryUsageAfterGc()));
        heardCollections++;
        notifyAll();
    }

    private long heapUsed(Map<String, MemoryUsage> pools) {
        long used = 0;
        for (Map.Entry<String, MemoryUsage> pool : pools.entrySet()) {
            if (heapPools.contains(pool.getKey())) {
                used += pool.getValue().getUsed();
            }
        }
        return used;
    }

    private static long collections() {
        long count = 0;
        for (GarbageCollectorMXBean gc : ManagementFactory.getGarbageCollectorMXBeans()) {
            count += Math.max(0, gc.getCollectionCount());
        }
        return count;
    }
}
