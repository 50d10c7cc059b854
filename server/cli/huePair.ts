/**
 * `npm run hue:pair -- --bridge URL`: the Hue link-button flow. It asks the bridge for a user until someone
 * presses the bridge's link button (30 s), then prints the HUE_USERNAME to put in the configuration.
 * A process entry like server/main.ts: it reads its arguments, writes to stdout/stderr, sets the exit code.
 */
import os from "node:os";
import { parseArgs } from "node:util";
import { RealClock } from "../../shared/clock.js";
import { deviceType } from "../devices/hue/hueApi.js";
import { HueRestClient } from "../devices/hue/HueRestClient.js";
import { pairBridge } from "../devices/hue/pairBridge.js";
import { cliArgs, runCli } from "./cliArgs.js";

const USAGE = `usage: npm run hue:pair -- --bridge http://BRIDGE-ADDRESS [--timeout SECONDS]

Press the round link button on the Hue bridge when asked (or just before): the bridge then creates a user
for DDR Cleaner, and this prints the HUE_BRIDGE_URL and HUE_USERNAME to configure.
`;

async function main(): Promise<number> {
  const cli = cliArgs("hue:pair", USAGE, () => {
    const { values } = parseArgs({
      options: {
        bridge: { type: "string" },
        timeout: { type: "string", default: "30" },
        help: { type: "boolean" },
      },
      strict: true,
    });
    return values.help ? "help" : values;
  });
  if (!cli.ok) return cli.exit;
  const args = cli.args;
  const bridge = parseBridgeUrl(args.bridge);
  const seconds = Number(args.timeout);
  if (!bridge || !(seconds > 0 && seconds <= 300)) {
    process.stderr.write(
      `hue:pair: ${bridge ? "--timeout must be 1-300 seconds" : "--bridge must be a URL like http://192.168.1.20"}\n${USAGE}`,
    );
    return 2;
  }
  const clock = new RealClock(1);
  const client = new HueRestClient({ bridgeUrl: bridge, clock, timeoutMs: 5000 });
  let told = false;
  const result = await pairBridge({
    client,
    clock,
    devicetype: deviceType(os.hostname()),
    timeoutMs: seconds * 1000,
    onWait: () => {
      if (told) return;
      told = true;
      process.stdout.write(
        `Press the link button on the bridge at ${bridge} (waiting up to ${seconds} s)...\n`,
      );
    },
  });
  if (!result.ok) {
    process.stderr.write(`hue:pair: ${result.error}\n`);
    return 1;
  }
  process.stdout.write(
    `Paired. Put this in the configuration:\n  HUE_BRIDGE_URL=${bridge}\n  HUE_USERNAME=${result.username}\n`,
  );
  return 0;
}

function parseBridgeUrl(text: string | undefined): string | null {
  if (!text) return null;
  try {
    const url = new URL(/^https?:\/\//.test(text) ? text : `http://${text}`);
    return url.protocol === "http:" || url.protocol === "https:" ? url.origin : null;
  } catch {
    return null;
  }
}

runCli("hue:pair", main);
