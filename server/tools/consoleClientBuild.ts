import path from "node:path";
import { fileURLToPath } from "node:url";
import type { Logger } from "../../shared/logger.js";
import { ensureClientBuild } from "./ensureClientBuild.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");

/**
 * This checkout's browser client, built by Vite into client/dist when missing or stale (see
 * ensureClientBuild): from client/ (sources, index.html, vite.config.ts), the shared/ contract it imports,
 * and package-lock.json (the three.js and mqtt versions bundled). Vite is loaded only when a build runs,
 * so a fresh build costs nothing and roles without the console never load it.
 */
export function buildConsoleClient(logger: Logger): Promise<"fresh" | "built"> {
  return ensureClientBuild({
    root: ROOT,
    sources: ["client", "shared", "package-lock.json"],
    outDir: path.join("client", "dist"),
    logger,
    build: async (dir) => {
      const vite = await import("vite");
      await vite.build({
        configFile: path.join(ROOT, "client", "vite.config.ts"),
        logLevel: "warn",
        build: { outDir: dir, emptyOutDir: true },
      });
    },
  });
}
