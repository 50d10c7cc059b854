import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");

/**
 * Fail before any test when the browser or the built client is missing, with the command that fixes it:
 * a skipped browser suite would look like a green one.
 */
export default function globalSetup(): void {
  const chromium = process.env.CHROMIUM_PATH ?? "/usr/bin/chromium";
  if (!fs.existsSync(chromium)) {
    throw new Error(
      `Chromium not found at ${chromium}. The browser tests need it: install it with ` +
        "`apt-get install -y chromium`, or point CHROMIUM_PATH at a Chromium binary.",
    );
  }
  const index = path.join(ROOT, "client", "dist", "index.html");
  if (!fs.existsSync(index)) {
    throw new Error(
      `The client is not built (${index} is missing): run \`npm run test:e2e\` or \`npm run build:client\`.`,
    );
  }
}
