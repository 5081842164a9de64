/* lcm-dump: prints every event of an LCM log as one JSON line.
 *
 *   {"channel": "...", "utime": <log timestamp, us>, "type": "xb.frame_t", "msg": {...}}
 *
 * Messages are decoded by fingerprint against every class of the project's
 * type jar (package xb) with the generated Java bindings, so every field of
 * every type is printed without a line of per-type code.  Events are read
 * with CheckedLog (the rules of lib/xb_logread.h): a damaged log is read to
 * its end, and one line on stderr says how many events and bytes were lost
 * (exit status 3).  A message the bindings cannot decode prints as an
 * unknown event and is counted.  Arrays of byte and int8_t (both byte[] in Java) up to 4096 bytes print as hex strings, longer
 * ones as {"len", "hex_prefix"}; events of unknown type print channel, size
 * and a hex prefix.  Exit status 1 for a missing or unreadable log, 3 when
 * events were lost to damage. */
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.io.BufferedOutputStream;
import java.lang.reflect.Array;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.Enumeration;
import java.util.HashMap;
import java.util.Map;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import java.util.regex.Pattern;

public class LcmDump {
    static final int FULL_BYTES = 4096;
    static final int PREFIX_BYTES = 64;

    public static void main(String[] args) throws Exception {
        String path = null;
        Pattern channel = null;
        for (int i = 0; i < args.length; i++) {
            if (args[i].equals("--help") || args[i].equals("-h")) {
                usage(System.out);
                return;
            } else if (args[i].equals("--channel") && i + 1 < args.length) {
                channel = Pattern.compile(args[++i]);
            } else if (args[i].startsWith("--channel=")) {
                channel = Pattern.compile(args[i].substring(10));
            } else if (path == null && !args[i].startsWith("-")) {
                path = args[i];
            } else {
                System.err.println("lcm-dump: unknown option " + args[i]);
                usage(System.err);
                System.exit(2);
            }
        }
        if (path == null) {
            usage(System.err);
            System.exit(2);
        }
        if (!new File(path).canRead()) {
            System.err.println("lcm-dump: cannot read log " + path);
            System.exit(1);
        }
        Map<Long, Class<?>> types = loadTypes();
        PrintStream out = new PrintStream(new BufferedOutputStream(System.out, 1 << 16), false, "UTF-8");
        int bad;
        boolean lost;
        try (CheckedLog log = new CheckedLog(path)) {
            bad = dump(log, types, channel, out);
            out.flush();
            lost = log.lost();
            if (lost)
                System.err.println("lcm-dump: " + path + ": " + log.summary());
        }
        if (bad > 0)
            System.err.println("lcm-dump: " + bad + " events failed to decode");
        if (lost)
            System.exit(3);
    }

    static void usage(PrintStream s) {
        s.println("usage: lcm-dump [--channel REGEX] LOG");
        s.println("Prints every event of the LCM log LOG as one JSON line:");
        s.println("  {\"channel\", \"utime\", \"type\", \"msg\"} for our types (package xb),");
        s.println("  {\"channel\", \"utime\", \"size\", \"hex_prefix\"} for others.");
    }

    static int dump(CheckedLog log, Map<Long, Class<?>> types, Pattern channel, PrintStream out) throws IOException {
        int bad = 0;
        while (true) {
            CheckedLog.Event ev = log.next();
            if (ev == null)
                return bad;
            if (channel != null && !channel.matcher(ev.channel).matches())
                continue;
            StringBuilder sb = new StringBuilder(256);
            sb.append("{\"channel\": ");
            str(sb, ev.channel);
            sb.append(", \"utime\": ").append(ev.utime);
            Class<?> cls = ev.data.length >= 8 ? types.get(fingerprint(ev.data)) : null;
            Object msg = null;
            if (cls != null) {
                try {
                    msg = cls.getConstructor(byte[].class).newInstance((Object) ev.data);
                } catch (Exception | OutOfMemoryError | StackOverflowError e) {
                    /* LCM's Java decoders trust counts too: a huge one fails the allocation */
                    bad++;
                }
            }
            if (msg != null) {
                sb.append(", \"type\": ");
                str(sb, cls.getName());
                sb.append(", \"msg\": ");
                value(sb, msg);
            } else {
                sb.append(", \"size\": ").append(ev.data.length).append(", \"hex_prefix\": \"");
                hex(sb, ev.data, Math.min(ev.data.length, PREFIX_BYTES));
                sb.append('"');
            }
            sb.append('}');
            out.println(sb);
        }
    }

    static long fingerprint(byte[] d) {
        long f = 0;
        for (int i = 0; i < 8; i++)
            f = (f << 8) | (d[i] & 0xFF);
        return f;
    }

    /* Every generated class in the jar that holds xb.frame_t. */
    static Map<Long, Class<?>> loadTypes() throws Exception {
        Map<Long, Class<?>> m = new HashMap<>();
        File jar = new File(Class.forName("xb.frame_t").getProtectionDomain().getCodeSource().getLocation().toURI());
        try (JarFile jf = new JarFile(jar)) {
            for (Enumeration<JarEntry> e = jf.entries(); e.hasMoreElements();) {
                String n = e.nextElement().getName();
                if (!n.startsWith("xb/") || !n.endsWith(".class") || n.contains("$"))
                    continue;
                Class<?> c = Class.forName(n.substring(0, n.length() - 6).replace('/', '.'));
                m.put(c.getField("LCM_FINGERPRINT").getLong(null), c);
            }
        }
        return m;
    }

    static void value(StringBuilder sb, Object v) throws IOException {
        if (v == null) {
            sb.append("null");
        } else if (v instanceof String) {
            str(sb, (String) v);
        } else if (v instanceof Double || v instanceof Float) {
            double d = ((Number) v).doubleValue();
            if (Double.isNaN(d) || Double.isInfinite(d))
                str(sb, Double.toString(d));
            else
                sb.append(v.toString());
        } else if (v instanceof Number || v instanceof Boolean) {
            sb.append(v.toString());
        } else if (v instanceof byte[]) {
            bytes(sb, (byte[]) v);
        } else if (v.getClass().isArray()) {
            sb.append('[');
            for (int i = 0, n = Array.getLength(v); i < n; i++) {
                if (i > 0)
                    sb.append(", ");
                value(sb, Array.get(v, i));
            }
            sb.append(']');
        } else {
            struct(sb, v);
        }
    }

    static void struct(StringBuilder sb, Object v) throws IOException {
        sb.append('{');
        boolean first = true;
        for (Field f : v.getClass().getDeclaredFields()) {
            int mod = f.getModifiers();
            if (Modifier.isStatic(mod) || !Modifier.isPublic(mod))
                continue;
            if (!first)
                sb.append(", ");
            first = false;
            str(sb, f.getName());
            sb.append(": ");
            try {
                value(sb, f.get(v));
            } catch (IllegalAccessException e) {
                throw new IOException(e);
            }
        }
        sb.append('}');
    }

    static void bytes(StringBuilder sb, byte[] b) {
        if (b.length <= FULL_BYTES) {
            sb.append('"');
            hex(sb, b, b.length);
            sb.append('"');
        } else {
            sb.append("{\"len\": ").append(b.length).append(", \"hex_prefix\": \"");
            hex(sb, b, PREFIX_BYTES);
            sb.append("\"}");
        }
    }

    static final char[] HEX = "0123456789abcdef".toCharArray();

    static void hex(StringBuilder sb, byte[] b, int n) {
        for (int i = 0; i < n; i++)
            sb.append(HEX[(b[i] >> 4) & 0xF]).append(HEX[b[i] & 0xF]);
    }

    static void str(StringBuilder sb, String s) {
        sb.append('"');
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"' || c == '\\')
                sb.append('\\').append(c);
            else if (c < 0x20)
                sb.append(String.format("\\u%04x", (int) c));
            else
                sb.append(c);
        }
        sb.append('"');
    }
}
