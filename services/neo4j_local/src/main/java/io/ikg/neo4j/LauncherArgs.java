package io.ikg.neo4j;

import java.nio.file.Path;
import java.util.Locale;

/** Command-line arguments of {@link Launcher}. */
record LauncherArgs(Path dataDir, String boltHost, int boltPort, long pageCacheBytes, long txTimeoutSeconds) {

    static final String USAGE = "usage: Launcher --data-dir DIR [--bolt-host 127.0.0.1] [--bolt-port 7687]"
            + " [--page-cache 512m] [--tx-timeout-s 120]\n"
            + "The password of the user IKG_NEO4J_USER (default neo4j) is read from the environment"
            + " variable IKG_NEO4J_PASSWORD, never from the command line.";

    static final String DEFAULT_HOST = "127.0.0.1";
    static final int DEFAULT_PORT = 7687;
    static final long DEFAULT_PAGE_CACHE = 512L * 1024 * 1024;
    static final long DEFAULT_TX_TIMEOUT_S = 120;

    static LauncherArgs parse(String[] argv) {
        Path dataDir = null;
        String host = DEFAULT_HOST;
        int port = DEFAULT_PORT;
        long pageCache = DEFAULT_PAGE_CACHE;
        long txTimeout = DEFAULT_TX_TIMEOUT_S;
        for (int i = 0; i < argv.length; i++) {
            String flag = argv[i];
            if (flag.equals("-h") || flag.equals("--help")) {
                throw new IllegalArgumentException("help requested");
            }
            if (i + 1 >= argv.length) {
                throw new IllegalArgumentException("missing value after " + flag);
            }
            String value = argv[++i];
            switch (flag) {
                case "--data-dir" -> dataDir = Path.of(value);
                case "--bolt-host" -> host = value;
                case "--bolt-port" -> port = parsePort(value);
                case "--page-cache" -> pageCache = parseSize(value);
                case "--tx-timeout-s" -> txTimeout = parseSeconds(value);
                default -> throw new IllegalArgumentException("unknown argument " + flag);
            }
        }
        if (dataDir == null) {
            throw new IllegalArgumentException("--data-dir is required");
        }
        if (host.isBlank()) {
            throw new IllegalArgumentException("--bolt-host must not be empty");
        }
        return new LauncherArgs(dataDir, host, port, pageCache, txTimeout);
    }

    private static long parseSeconds(String value) {
        long seconds;
        try {
            seconds = Long.parseLong(value);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--tx-timeout-s is not a whole number of seconds: " + value, e);
        }
        if (seconds < 1) {
            throw new IllegalArgumentException("--tx-timeout-s must be at least 1: " + value);
        }
        return seconds;
    }

    private static int parsePort(String value) {
        int port;
        try {
            port = Integer.parseInt(value);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--bolt-port is not a number: " + value, e);
        }
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("--bolt-port out of range: " + value);
        }
        return port;
    }

    /** Parses sizes such as {@code 512m}, {@code 1g}, {@code 65536k} or a plain byte count. */
    static long parseSize(String value) {
        String v = value.trim().toLowerCase(Locale.ROOT);
        long unit = 1;
        if (!v.isEmpty()) {
            switch (v.charAt(v.length() - 1)) {
                case 'k' -> unit = 1024L;
                case 'm' -> unit = 1024L * 1024;
                case 'g' -> unit = 1024L * 1024 * 1024;
                default -> unit = 1;
            }
        }
        String digits = unit == 1 ? v : v.substring(0, v.length() - 1);
        long n;
        try {
            n = Long.parseLong(digits);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad size " + value + " (expected e.g. 512m or 1g)", e);
        }
        if (n <= 0) {
            throw new IllegalArgumentException("size must be positive: " + value);
        }
        return Math.multiplyExact(n, unit);
    }
}
