/* The checked LCM log reader of lib/xb_logread.h, in Java for lcm-dump:
 * LCM's lcm.logging.Log trusts the lengths in an event header (a data length
 * of 0x7fffffff asks for a 2 GB array) and gives up at the first damage.
 * Same rules as the C reader: a header must start with the sync word
 * 0xEDA1DA01, have a channel length of 1..255 printable characters and a
 * data length of 0..64 MB that ends inside the file, and be followed by the
 * next sync word or the end of the file; otherwise the reader skips to the
 * next sync word and counts the damaged region, the bytes skipped and the
 * events lost (from the event numbers around it when they fit its size,
 * else one). */
import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;

public class CheckedLog implements AutoCloseable {
    static final int SYNC = 0xEDA1DA01;
    static final int HEADER = 28;
    static final int MAX_CHANNEL = 255;
    static final int MAX_DATA = 64 << 20;
    static final int MIN_EVENT = HEADER + 1;

    public static class Event {
        public long eventNumber, utime, offset;
        public String channel;
        public byte[] data;
    }

    private final RandomAccessFile f;
    private final long size;
    private long pos;
    public long events, damaged, eventsLost, bytesLost, restarts;
    public String firstDamage = "";
    private boolean haveLast, inDamage;
    private long lastEventNumber, damageStart;

    public CheckedLog(String path) throws IOException {
        f = new RandomAccessFile(path, "r");
        size = f.length();
    }

    public void close() throws IOException { f.close(); }

    public boolean lost() { return eventsLost > 0 || bytesLost > 0; }

    public String summary() {
        StringBuilder s = new StringBuilder().append(events).append(" events");
        if (damaged > 0)
            s.append("; ").append(damaged).append(damaged == 1 ? " damaged region" : " damaged regions")
             .append(" (first ").append(firstDamage).append("), ").append(eventsLost)
             .append(eventsLost == 1 ? " event and " : " events and ").append(bytesLost).append(" bytes lost");
        if (restarts > 0)
            s.append("; ").append(restarts).append(restarts == 1 ? " logger restart" : " logger restarts");
        return s.toString();
    }

    /* The end of the file, or the next sync word (its beginning, if the file ends inside it). */
    private boolean syncFollows(long end) throws IOException {
        byte[] sync = {(byte) 0xED, (byte) 0xA1, (byte) 0xDA, (byte) 0x01};
        int n = (int) Math.min(4, size - end);
        f.seek(end);
        for (int i = 0; i < n; i++)
            if ((byte) f.read() != sync[i])
                return false;
        return true;
    }

    private long findSync(long from) throws IOException {
        byte[] chunk = new byte[65536];
        for (long at = from; at + 4 <= size; at += chunk.length - 3) {
            int n = (int) Math.min(chunk.length, size - at);
            f.seek(at);
            f.readFully(chunk, 0, n);
            for (int i = 0; i + 4 <= n; i++)
                if (chunk[i] == (byte) 0xED && chunk[i + 1] == (byte) 0xA1 && chunk[i + 2] == (byte) 0xDA
                        && chunk[i + 3] == (byte) 0x01)
                    return at + i;
            if (n < chunk.length)
                break;
        }
        return -1;
    }

    private void noteDamage(String what) {
        if (inDamage)
            return;
        inDamage = true;
        damageStart = pos;
        damaged++;
        if (firstDamage.isEmpty())
            firstDamage = "at byte " + pos + ": " + what;
    }

    private void closeDamage(long end, Long nextNumber) {
        if (!inDamage)
            return;
        long bytes = end - damageStart, lostNow = 1;
        if (nextNumber != null && haveLast && nextNumber > lastEventNumber
                && nextNumber - lastEventNumber - 1 <= bytes / MIN_EVENT + 1)
            lostNow = nextNumber - lastEventNumber - 1;
        else if (nextNumber == null && bytes == 0)
            lostNow = 0;
        bytesLost += bytes;
        eventsLost += lostNow;
        inDamage = false;
    }

    private void resync(String what) throws IOException {
        noteDamage(what);
        long q = findSync(pos + 1);
        pos = q < 0 ? size : q;
    }

    /* The next good event, or null at the end of the file. */
    public Event next() throws IOException {
        while (pos < size) {
            if (size - pos < HEADER) {
                noteDamage("cut-off event header at the end");
                break;
            }
            f.seek(pos);
            int sync = f.readInt();
            long num = f.readLong(), utime = f.readLong();
            long cl = f.readInt(), dl = f.readInt();
            if (sync != SYNC) {
                resync("no sync word");
                continue;
            }
            long end = pos + HEADER + cl + dl;
            if (cl < 1 || cl > MAX_CHANNEL || dl < 0 || dl > MAX_DATA || end > size) {
                resync(end > size && cl >= 1 && dl >= 0 ? "event longer than the rest of the file"
                                                        : "impossible channel or data length");
                continue;
            }
            if (!syncFollows(end)) {
                resync("event lengths do not meet the next event");
                continue;
            }
            byte[] ch = new byte[(int) cl];
            byte[] data = new byte[(int) dl];
            f.seek(pos + HEADER);
            f.readFully(ch);
            f.readFully(data);
            boolean printable = true;
            for (byte b : ch)
                printable &= b >= 0x21 && b <= 0x7e;
            if (!printable) {
                resync("channel name not printable");
                continue;
            }
            closeDamage(pos, num);
            if (haveLast && num <= lastEventNumber && num < 100) /* a logger appending numbers from 0 */
                restarts++;
            Event e = new Event();
            e.eventNumber = num;
            e.utime = utime;
            e.offset = pos;
            e.channel = new String(ch, StandardCharsets.US_ASCII);
            e.data = data;
            haveLast = true;
            lastEventNumber = num;
            events++;
            pos = end;
            return e;
        }
        pos = size;
        closeDamage(size, null);
        return null;
    }
}
