package io.ikg.neo4j;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.regex.Pattern;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import org.neo4j.configuration.GraphDatabaseInternalSettings;
import org.neo4j.configuration.GraphDatabaseSettings;
import org.neo4j.configuration.connectors.BoltConnector;
import org.neo4j.configuration.connectors.HttpConnector;
import org.neo4j.configuration.connectors.HttpsConnector;
import org.neo4j.configuration.helpers.SocketAddress;
import org.neo4j.dbms.api.DatabaseManagementService;
import org.neo4j.dbms.api.DatabaseManagementServiceBuilder;
import org.neo4j.graphdb.GraphDatabaseService;
import org.neo4j.logging.Level;
import org.neo4j.logging.log4j.Log4jLogProvider;

/**
 * Runs a Neo4j 5.26 Community DBMS embedded in this JVM and exposes it over Bolt.
 *
 * <pre>
 *   java [jvm flags] -cp 'target/classes:target/lib/*' io.ikg.neo4j.Launcher \
 *        --data-dir DIR --bolt-host 127.0.0.1 --bolt-port 7687 [--page-cache 512m]
 * </pre>
 *
 * <p>Everything Neo4j writes (store files, transaction logs, debug.log, the JVM temp dir) goes
 * under {@code --data-dir}. Once the default database is available it prints exactly one line,
 * {@code READY bolt://HOST:PORT}, to stdout; the user log goes to stderr. SIGTERM (or SIGINT)
 * runs a shutdown hook that shuts the DBMS down cleanly (checkpoint + close of the store) and then
 * exits with status 0.
 */
public final class Launcher {

    /** Exit status for bad arguments or a failed start. */
    private static final int EXIT_FAILURE = 1;

    /** Status the shutdown hook exits with; raised to EXIT_FAILURE when start-up failed. */
    private static volatile int exitStatus = 0;

    private Launcher() {}

    public static void main(String[] argv) {
        LauncherArgs args;
        try {
            args = LauncherArgs.parse(argv);
        } catch (IllegalArgumentException e) {
            System.err.println("ikg-neo4j-launcher: " + e.getMessage());
            System.err.println(LauncherArgs.USAGE);
            System.exit(2);
            return;
        }
        try {
            run(args);
        } catch (Throwable t) { // report anything, including errors thrown while starting Neo4j
            System.err.println("ikg-neo4j-launcher: failed to start Neo4j: " + t);
            t.printStackTrace(System.err);
            System.err.flush();
            exitStatus = EXIT_FAILURE;
            System.exit(EXIT_FAILURE);
        }
    }

    private static void run(LauncherArgs args) throws IOException, InterruptedException {
        Path dataDir = args.dataDir().toAbsolutePath().normalize();
        Path logsDir = dataDir.resolve("logs");
        Path tmpDir = dataDir.resolve("tmp");
        Files.createDirectories(logsDir);
        Files.createDirectories(tmpDir);
        // Netty and the JDK extract native helpers / temp files into java.io.tmpdir: keep those
        // inside the data dir too. Set before any Neo4j or Netty class is initialised.
        System.setProperty("java.io.tmpdir", tmpDir.toString());

        PrintStream stdout = System.out;
        PrintStream stderr = System.err;
        Log4jLogProvider userLog = new Log4jLogProvider(stderr, Level.INFO);

        DatabaseManagementServiceBuilder builder = new DatabaseManagementServiceBuilder(dataDir)
                // Layout: DIR/databases, DIR/transactions, DIR/logs/debug.log, DIR/tmp.
                .setConfig(GraphDatabaseSettings.data_directory, dataDir)
                .setConfig(GraphDatabaseSettings.logs_directory, logsDir)
                // Bolt only, with authentication: the user's password is set from the environment
                // once the DBMS is up (see setPassword). The Python launcher binds a loopback
                // host unless IKG_NEO4J_ALLOW_REMOTE is set.
                .setConfig(GraphDatabaseSettings.auth_enabled, true)
                // A server-side bound on every transaction, whatever the client asks for.
                .setConfig(GraphDatabaseSettings.transaction_timeout, Duration.ofSeconds(args.txTimeoutSeconds()))
                // Check for timed-out transactions every 100 ms (default 2 s), so a query past its
                // timeout stops close to it and stops taking CPU from the others.
                .setConfig(GraphDatabaseSettings.transaction_monitor_check_interval, Duration.ofMillis(100))
                .setConfig(GraphDatabaseSettings.default_listen_address, new SocketAddress(args.boltHost()))
                .setConfig(GraphDatabaseSettings.default_advertised_address, new SocketAddress(args.boltHost()))
                .setConfig(BoltConnector.enabled, true)
                .setConfig(BoltConnector.listen_address, new SocketAddress(args.boltHost(), args.boltPort()))
                .setConfig(BoltConnector.advertised_address, new SocketAddress(args.boltHost(), args.boltPort()))
                .setConfig(BoltConnector.encryption_level, BoltConnector.EncryptionLevel.DISABLED)
                // Keep-alive NOOPs only while a result streams (not between requests). With ALL,
                // the default, the server hints a receive timeout to the driver, which then
                // wraps every socket read in its own timer task: 10-30 % of the Python driver's
                // CPU per point read in most A/B runs. The service
                // bounds each call itself instead (GraphClient, IKG_NEO4J_READ_TIMEOUT_S).
                .setConfig(BoltConnector.connection_keep_alive_type, BoltConnector.KeepAliveRequestType.STREAMING)
                .setConfig(HttpConnector.enabled, false)
                .setConfig(HttpsConnector.enabled, false)
                // Server-side routing would open a second listener (port 7688); a single local
                // instance does not need it.
                .setConfig(GraphDatabaseSettings.routing_enabled, false)
                // Memory for a 2-core / 24 GiB machine shared with training jobs: a fixed page
                // cache (Neo4j's default would be ~50% of free RAM minus heap), transaction memory
                // left at its defaults (bounded by the heap, which the JVM command line caps).
                .setConfig(GraphDatabaseSettings.pagecache_memory, args.pageCacheBytes())
                // Nothing leaves the machine: no usage-data reporting.
                .setConfig(GraphDatabaseSettings.udc_enabled, false)
                // Give in-flight transactions a bounded time to finish on shutdown.
                .setConfig(GraphDatabaseSettings.shutdown_transaction_end_timeout, Duration.ofSeconds(10))
                // Netty's graceful shutdown waits for a quiet period (default 5 s) on each of the
                // Bolt event-loop groups; 1 s keeps SIGTERM -> exit at ~3 s instead of ~12 s.
                .setConfig(GraphDatabaseInternalSettings.netty_server_shutdown_quiet_period, 1)
                .setUserLogProvider(userLog);

        DatabaseManagementService dbms = builder.build();
        registerShutdownHook(dbms, userLog, stderr);

        GraphDatabaseService db = dbms.database(GraphDatabaseSettings.DEFAULT_DATABASE_NAME);
        long deadline = System.nanoTime() + Duration.ofMinutes(5).toNanos();
        while (!db.isAvailable(1_000)) {
            if (System.nanoTime() > deadline) {
                throw new IllegalStateException("database 'neo4j' not available after 5 minutes");
            }
        }
        setPassword(dbms);
        stdout.println("READY bolt://" + args.boltHost() + ":" + args.boltPort());
        stdout.flush();

        // Park the main thread; the shutdown hook ends the process.
        new CountDownLatch(1).await();
    }

    private static final Pattern USER_NAME = Pattern.compile("[A-Za-z][A-Za-z0-9_]{0,63}");

    /**
     * Makes IKG_NEO4J_USER (default neo4j) log in with IKG_NEO4J_PASSWORD. The embedded API runs
     * with full rights, so this works on a fresh store (where neo4j/neo4j would require a change)
     * and on an existing one alike. The password never appears on the command line or in a log.
     */
    private static void setPassword(DatabaseManagementService dbms) {
        String password = System.getenv("IKG_NEO4J_PASSWORD");
        if (password == null || password.length() < 8) {
            throw new IllegalStateException("IKG_NEO4J_PASSWORD must be set to at least 8 characters");
        }
        String user = System.getenv().getOrDefault("IKG_NEO4J_USER", "neo4j");
        if (!USER_NAME.matcher(user).matches()) {
            throw new IllegalStateException("IKG_NEO4J_USER must be a plain identifier");
        }
        GraphDatabaseService system = dbms.database(GraphDatabaseSettings.SYSTEM_DATABASE_NAME);
        Map<String, Object> params = Map.of("password", password);
        system.executeTransactionally(
                "CREATE USER `" + user + "` IF NOT EXISTS SET PASSWORD $password CHANGE NOT REQUIRED", params);
        try {
            system.executeTransactionally(
                    "ALTER USER `" + user + "` SET PASSWORD $password CHANGE NOT REQUIRED", params);
        } catch (RuntimeException e) {
            // Setting the password it already has is refused; anything else is a real failure.
            if (!String.valueOf(e.getMessage()).contains("same")) {
                throw e;
            }
        }
    }

    private static void registerShutdownHook(
            DatabaseManagementService dbms, Log4jLogProvider userLog, PrintStream stderr) {
        AtomicBoolean done = new AtomicBoolean(false);
        Thread hook = new Thread(() -> {
            if (!done.compareAndSet(false, true)) {
                return;
            }
            int status = exitStatus;
            stderr.println("ikg-neo4j-launcher: shutdown requested, stopping Neo4j");
            stderr.flush();
            try {
                // Waits for (or times out) open transactions, checkpoints and closes the store.
                dbms.shutdown();
                stderr.println("ikg-neo4j-launcher: SHUTDOWN COMPLETE (clean)");
            } catch (Throwable t) {
                status = EXIT_FAILURE;
                stderr.println("ikg-neo4j-launcher: shutdown failed: " + t);
                t.printStackTrace(stderr);
            } finally {
                userLog.close();
                System.out.flush();
                stderr.flush();
            }
            // A JVM ended by SIGTERM exits with 143 by default; after a clean shutdown we report
            // success instead. halt() is safe here: the DBMS is closed and streams are flushed.
            Runtime.getRuntime().halt(status);
        }, "ikg-neo4j-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
    }
}
