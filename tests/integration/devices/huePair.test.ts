import { spawn } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, afterEach, beforeAll, describe, expect, it } from "vitest";
import { HueRestClient } from "../../../server/devices/hue/HueRestClient.js";
import { pairBridge, type PairResult } from "../../../server/devices/hue/pairBridge.js";
import { MockHueBridge } from "../../../server/devices/hue-mock/MockHueBridge.js";
import { RealClock, VirtualClock } from "../../../shared/clock.js";
import { silentLogger } from "../../../shared/logger.js";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");
const bridges: MockHueBridge[] = [];

async function startBridge(clock: VirtualClock | RealClock) {
  const bridge = new MockHueBridge({ host: "127.0.0.1", port: 0, clock, logger: silentLogger });
  await bridge.start();
  bridges.push(bridge);
  return bridge;
}

afterEach(async () => {
  for (const b of bridges.splice(0)) await b.stop();
});

/** Runs the pairing on virtual time: whenever it waits, `between(attempt)` runs, then time jumps the wait. */
async function pairOnVirtualTime(
  bridge: MockHueBridge,
  clock: VirtualClock,
  between: (attempt: number) => void = () => {},
) {
  const client = new HueRestClient({ bridgeUrl: bridge.url, clock, timeoutMs: 5000 });
  const waits: number[] = [];
  let wake: (() => void) | null = null;
  let result: PairResult | null = null;
  const done = pairBridge({
    client,
    clock,
    devicetype: "ddr-cleaner#test",
    onWait: (ms, attempt) => {
      waits.push(ms);
      between(attempt);
      wake?.();
    },
  }).then((r) => {
    result = r;
    wake?.();
  });
  while (result === null) {
    await new Promise<void>((resolve) => (wake = resolve));
    if (result === null) clock.advance(waits.at(-1) ?? 0);
  }
  await done;
  return { result: result as PairResult, waits };
}

describe("pairing (the link-button flow)", () => {
  it("without the button: retries on error 101 every second for 30 s, then says so", async () => {
    const clock = new VirtualClock(0);
    const bridge = await startBridge(clock);
    const { result, waits } = await pairOnVirtualTime(bridge, clock);
    expect(result).toEqual({
      ok: false,
      error: "the link button was not pressed within 30 s (Hue error 101)",
    });
    expect(waits).toEqual(Array(30).fill(1000));
    expect(bridge.requests.filter((q) => q.method === "POST" && q.path === "/api")).toHaveLength(31);
    expect(JSON.parse(bridge.requests[0]?.body ?? "{}")).toEqual({ devicetype: "ddr-cleaner#test" });
  });

  it("with the button pressed while it waits: gets a user the bridge whitelists", async () => {
    const clock = new VirtualClock(0);
    const bridge = await startBridge(clock);
    const { result, waits } = await pairOnVirtualTime(bridge, clock, (attempt) => {
      if (attempt === 5) bridge.model.pressLinkButton();
    });
    expect(waits).toHaveLength(5);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.username).toMatch(/^[0-9a-f]{40}$/);
    expect(bridge.model.isWhitelisted(result.username)).toBe(true);
  });

  it("with the button pressed before: pairs at the first attempt", async () => {
    const clock = new VirtualClock(0);
    const bridge = await startBridge(clock);
    bridge.model.pressLinkButton();
    const { result, waits } = await pairOnVirtualTime(bridge, clock);
    expect(result.ok).toBe(true);
    expect(waits).toEqual([]);
  });

  it("stops at once on anything but 101, saying why", async () => {
    const clock = new VirtualClock(0);
    const bridge = await startBridge(clock);
    bridge.model.inject({ kind: "status", status: 404 });
    expect((await pairOnVirtualTime(bridge, clock)).result).toEqual({
      ok: false,
      error: "the bridge answered HTTP 404; is this a Hue bridge?",
    });
    const url = bridge.url;
    await bridge.stop();
    const client = new HueRestClient({ bridgeUrl: url, clock, timeoutMs: 5000 });
    expect(await pairBridge({ client, clock, devicetype: "ddr-cleaner#test" })).toEqual({
      ok: false,
      error: expect.stringMatching(/^cannot reach the bridge \(ECONN(REFUSED|RESET)\)$/) as unknown,
    });
  });
});

/** `npm run hue:pair -- …` as its own process (server/cli/huePair.ts built for this file). */
function runCli(
  cli: ChildBuild,
  args: string[],
): Promise<{ code: number | null; stdout: string; stderr: string }> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [cli.entry, ...args], {
      cwd: ROOT,
      env: { ...process.env, NO_COLOR: "1" },
    });
    let stdout = "";
    let stderr = "";
    child.stdout.on("data", (c: Buffer) => (stdout += c.toString()));
    child.stderr.on("data", (c: Buffer) => (stderr += c.toString()));
    child.once("error", reject);
    child.once("close", (code) => resolve({ code, stdout, stderr }));
  });
}

describe("npm run hue:pair", () => {
  let cli: ChildBuild;
  beforeAll(async () => {
    cli = await buildChild("server/cli/huePair.ts");
  });
  afterAll(async () => {
    await cli?.remove();
  });

  it("prints the username to configure once the button is pressed", async () => {
    const bridge = await startBridge(new RealClock(1));
    bridge.model.pressLinkButton();
    const { code, stdout } = await runCli(cli, ["--bridge", bridge.url]);
    expect(code).toBe(0);
    const username = /HUE_USERNAME=([0-9a-f]{40})/.exec(stdout)?.[1] ?? "";
    expect(stdout).toContain(`HUE_BRIDGE_URL=${bridge.url}`);
    expect(bridge.model.isWhitelisted(username)).toBe(true);
    const devicetype = (JSON.parse(bridge.requests[0]?.body ?? "{}") as { devicetype: string }).devicetype;
    expect(devicetype).toMatch(/^ddr-cleaner#.{1,19}$/);
  }, 30_000);

  it("refuses a missing or bad --bridge with the usage and exit code 2", async () => {
    const none = await runCli(cli, []);
    expect(none.code).toBe(2);
    expect(none.stderr).toMatch(/--bridge must be a URL[\s\S]*usage: npm run hue:pair/);
    const bad = await runCli(cli, ["--bridge", "http://x", "--timeout", "0"]);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/--timeout must be 1-300 seconds/);
  }, 30_000);
});
