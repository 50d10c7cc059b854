/**
 * The process entry: the only place that reads process.env. It validates the config (one line naming the
 * variable on error), boots the roles through the composition root, and stops cleanly on SIGINT/SIGTERM.
 */
import { bootSystem } from "./system.js";
import { ConfigError, loadConfig } from "./config.js";
import { createLogger } from "./logger.js";
import { buildConsoleClient } from "./tools/consoleClientBuild.js";

async function main(): Promise<void> {
  let config;
  try {
    config = loadConfig(process.env);
  } catch (err) {
    if (err instanceof ConfigError) {
      process.stderr.write(`ddr-cleaner: bad configuration: ${err.message}\n`);
      process.exit(2);
    }
    throw err;
  }
  // Only the console serves the client: build it when it is missing or stale, never twice at once.
  if (config.roles.includes("console"))
    await buildConsoleClient(createLogger(config.logLevel).child({ component: "client-build" }));
  const system = await bootSystem(config, { announce: (line) => process.stdout.write(`\n  ${line}\n\n`) });
  if (system.url) process.stdout.write(`DDR Cleaner console: http://localhost:${system.ports.http}\n`);
  // One machine-readable line once every role is up (scripts and tests that start the roles as processes).
  const ready = { roles: config.roles, robots: config.robots, ports: system.ports };
  process.stdout.write(`DDR Cleaner ready ${JSON.stringify(ready)}\n`);
  let stopping = false;
  const shutdown = () => {
    if (stopping) return;
    stopping = true;
    system.stop().then(
      () => process.exit(0),
      () => process.exit(1),
    );
  };
  process.on("SIGINT", shutdown);
  process.on("SIGTERM", shutdown);
}

main().catch((err: unknown) => {
  process.stderr.write(`ddr-cleaner: ${(err as Error).message}\n`);
  process.exit(1);
});
