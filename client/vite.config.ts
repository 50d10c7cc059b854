import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

/**
 * The browser client. `npm run build:client` writes client/dist, which the console server serves.
 * `vite dev --config client/vite.config.ts` serves the sources and proxies the REST API and the MQTT
 * WebSocket to a server already running on port 3000 (`npm start`), so the page behaves as in production.
 */
const root = fileURLToPath(new URL(".", import.meta.url));
const backend = "http://127.0.0.1:3000";

export default defineConfig({
  root,
  base: "/",
  build: {
    outDir: "dist",
    emptyOutDir: true,
    // three.js alone is ~600 kB minified; one chunk is fine for a single-page console.
    chunkSizeWarningLimit: 1200,
  },
  server: {
    proxy: {
      "/api": { target: backend, changeOrigin: false },
      "/mqtt": { target: backend, ws: true, changeOrigin: false },
    },
  },
});
