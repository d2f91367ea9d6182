package org.areaprotection.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The bench's peak heap: what is held during the stretch counts, garbage from before it does not. */
class HeapPeakTest {
    private static final int MB = 1 << 20;
    private static volatile byte[] sink;

    @Test
    void anArrayHeldDuringTheStretchIsInThePeak() {
        try (HeapPeak peak = HeapPeak.start()) {
            sink = new byte[96 * MB];
            long bytes = peak.bytes();
            sink = null;
            assertTrue(bytes >= 96L * MB, "peak " + (bytes >> 20) + " MB with 96 MB held");
            assertTrue(bytes <= Runtime.getRuntime().maxMemory(), "peak " + (bytes >> 20) + " MB above the maximum heap");
        }
    }

    @Test
    void garbageFromBeforeTheStretchIsNotInThePeak() {
        sink = new byte[256 * MB];
        sink = null;
        try (HeapPeak peak = HeapPeak.start()) {
            // the start's own collection saw the garbage before collecting it; that report must not count
            long bytes = peak.bytes() - inUse();
            assertTrue(bytes < 128L * MB, "peak " + (bytes >> 20) + " MB: the garbage collected at the start was counted");
        }
    }

    private static long inUse() {
        return java.lang.management.ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
    }

    @Test
    void whatACollectionKeepsIsCountedAndWhatItFreesIsNot() {
        try (HeapPeak peak = HeapPeak.start()) {
            long live = inUse(); // the suite's own live data, just collected
            byte[] kept = new byte[64 * MB];
            sink = new byte[128 * MB];
            sink = null;
            System.gc(); // frees the 128 MB, keeps the 64 MB
            long keptBytes = peak.keptBytes();
            long inUse = peak.bytes();
            assertTrue(keptBytes - live >= 64L * MB && keptBytes - live < 128L * MB,
                    "kept " + ((keptBytes - live) >> 20) + " MB beyond the live data with 64 MB more live");
            assertTrue(inUse - live >= 192L * MB, "peak in use " + (inUse >> 20) + " MB with 192 MB allocated before the collection");
            assertTrue(kept.length > 0);
        }
    }
}
