import net from "node:net";
import { afterEach, describe, expect, it } from "vitest";
import { VirtualClock } from "../../shared/clock.js";
import { trackBuses, type BusTracker } from "./busTracker.js";
import { probeProblems, takeProbe, type Probe } from "./probe.js";

const base: Probe = {
  simMs: 0,
  heapUsed: 100 * 2 ** 20,
  resources: { TCPSocketWrap: 4, Timeout: 3 },
  listeners: { Socket: 20, "bus handler": 5 },
  buses: 2,
  clockTimers: 4,
};

describe("probeProblems", () => {
  it("finds nothing between two equal probes, nor when the heap shrank or grew less than the limit", () => {
    expect(probeProblems(base, { ...base, simMs: 60_000 }, { heapGrowth: 0.1 })).toEqual([]);
    expect(probeProblems(base, { ...base, heapUsed: 60 * 2 ** 20 }, { heapGrowth: 0.1 })).toEqual([]);
    expect(probeProblems(base, { ...base, heapUsed: 109.9 * 2 ** 20 }, { heapGrowth: 0.1 })).toEqual([]);
  });

  it.each<[string, Partial<Probe>, RegExp]>([
    ["heap +11 %", { heapUsed: 111 * 2 ** 20 }, /^heap grew 11\.0 % \(100\.0 → 111\.0 MB\), more than 10 %$/],
    ["a socket more", { resources: { TCPSocketWrap: 5, Timeout: 3 } }, /^resource TCPSocketWrap: 4 .* 5 /],
    ["a new kind of resource", { resources: { ...base.resources, FSReqCallback: 1 } }, /FSReqCallback: 0/],
    ["a timer less", { resources: { TCPSocketWrap: 4, Timeout: 2 } }, /^resource Timeout: 3 .* 2 /],
    ["a socket listener more", { listeners: { Socket: 21, "bus handler": 5 } }, /^listeners on Socket: 20/],
    ["an MQTT connection more", { buses: 3 }, /^MQTT connections: 2 after warm-up, 3 at the end$/],
    ["a virtual timer more", { clockTimers: 5 }, /^virtual-clock timers: 4 after warm-up, 5 at the end$/],
  ])("reports %s", (_what, change, expected) => {
    const problems = probeProblems(base, { ...base, ...change }, { heapGrowth: 0.1 });
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatch(expected);
  });
});

describe("takeProbe", () => {
  let tracker: BusTracker | undefined;
  const servers: net.Server[] = [];
  afterEach(async () => {
    tracker?.restore();
    for (const s of servers.splice(0)) await new Promise((r) => s.close(r));
  });

  it("sees a server, a listener on it, and a timer on the virtual clock that were added", async () => {
    tracker = trackBuses();
    const clock = new VirtualClock(0);
    const src = { clock, sim: null, buses: tracker };
    const before = takeProbe(src);
    const server = net.createServer();
    servers.push(server);
    await new Promise<void>((r) => server.listen(0, "127.0.0.1", r));
    server.on("connection", () => undefined);
    clock.timeout(1000, () => undefined);
    const after = takeProbe(src);
    expect(after.resources.TCPServerWrap ?? 0).toBe((before.resources.TCPServerWrap ?? 0) + 1);
    expect(after.listeners.Server ?? 0).toBeGreaterThan(before.listeners.Server ?? 0);
    expect(after.clockTimers).toBe(before.clockTimers + 1);
    expect(probeProblems(before, after, { heapGrowth: 0.1 }).length).toBeGreaterThanOrEqual(3);
  });
});
