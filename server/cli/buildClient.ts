/**
 * `npm run build:client`: the browser client into client/dist, only when missing or built from other
 * sources (server/tools/consoleClientBuild.ts); `npm start` does the same when it runs the console.
 */
import { createLogger } from "../logger.js";
import { buildConsoleClient } from "../tools/consoleClientBuild.js";

buildConsoleClient(createLogger("info")).then(
  (did) => process.stdout.write(`client build: ${did === "fresh" ? "up to date" : "built"}\n`),
  (err: unknown) => {
    process.stderr.write(`build:client: ${(err as Error).message}\n`);
    process.exit(1);
  },
);
