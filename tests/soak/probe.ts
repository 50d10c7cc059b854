import { EventEmitter } from "node:events";
import type { VirtualClock } from "../../shared/clock.js";
import type { SimRunner } from "../../sim/SimRunner.js";
import { listenerTotal, type BusTracker } from "./busTracker.js";

/** What the process holds at one moment of a soak: memory, OS resources, listeners, timers. */
export interface Probe {
  /** ms of simulated time */
  simMs: number;
  /** bytes of V8 heap in use after a forced full GC */
  heapUsed: number;
  /** process.getActiveResourcesInfo() by kind: TCPSocketWrap, TCPServerWrap, Timeout, … */
  resources: Record<string, number>;
  /** listeners held, by where they hang: "Socket", "Server", … (the live handles), "mqtt client", "bus handler", "sim" */
  listeners: Record<string, number>;
  /** live MQTT connections of this process (MqttBus) */
  buses: number;
  /** timers pending on the virtual clock: every component's timer runs on it */
  clockTimers: number;
}

type Gc = () => void;

/** The forced GC of `node --expose-gc`; a soak without it cannot tell a leak from garbage. */
export function requireGc(): Gc {
  const gc = (globalThis as { gc?: Gc }).gc;
  if (typeof gc !== "function")
    throw new Error("the soak needs a forced GC: run node with --expose-gc (npm run soak does)");
  return gc;
}

function countBy(names: readonly string[]): Record<string, number> {
  const out: Record<string, number> = {};
  for (const n of names) out[n] = (out[n] ?? 0) + 1;
  return sorted(out);
}

function sorted(rec: Record<string, number>): Record<string, number> {
  return Object.fromEntries(Object.entries(rec).sort(([a], [b]) => a.localeCompare(b)));
}

// Node's list of live handle objects (sockets, servers): undocumented but stable since Node 0.x, and the
// only way to count the listeners on sockets that components own privately.
const activeHandles = (): unknown[] =>
  (process as unknown as { _getActiveHandles(): unknown[] })._getActiveHandles();

// SimRunner's listener sets are private; the soak counts them by name.
interface SimInternals {
  eventListeners: Set<unknown>;
  snapshotListeners: Set<unknown>;
}

export interface ProbeSources {
  clock: VirtualClock;
  sim: SimRunner | null;
  buses: BusTracker;
}

/** Force a full GC (twice: finalizers free more) and count what the process holds. */
export function takeProbe(src: ProbeSources, gc: Gc = requireGc()): Probe {
  gc();
  gc();
  const heapUsed = process.memoryUsage().heapUsed;
  const listeners: Record<string, number> = {};
  const add = (k: string, n: number) => (listeners[k] = (listeners[k] ?? 0) + n);
  for (const h of activeHandles())
    if (h instanceof EventEmitter)
      add(h.constructor.name || "EventEmitter", listenerTotal(h as EventEmitter));
  const buses = src.buses.live();
  for (const b of buses) {
    add("mqtt client", b.clientListeners);
    add("bus handler", b.handlers);
  }
  if (src.sim) {
    const inner = src.sim as unknown as SimInternals;
    add("sim", inner.eventListeners.size + inner.snapshotListeners.size);
  }
  return {
    simMs: src.clock.now(),
    heapUsed,
    resources: countBy(process.getActiveResourcesInfo()),
    listeners: sorted(listeners),
    buses: buses.length,
    clockTimers: src.clock.pending(),
  };
}

export interface ProbeLimits {
  /** largest allowed heap growth from the first probe to the last, as a fraction (0.1: 10 %) */
  heapGrowth: number;
}

/** Everything that grew (or shrank) between two probes taken in the same situation; [] when stable. */
export function probeProblems(warm: Probe, end: Probe, limits: ProbeLimits): string[] {
  const problems: string[] = [];
  const growth = (end.heapUsed - warm.heapUsed) / warm.heapUsed;
  if (growth > limits.heapGrowth)
    problems.push(
      `heap grew ${(growth * 100).toFixed(1)} % (${mb(warm.heapUsed)} → ${mb(end.heapUsed)} MB), more than ${limits.heapGrowth * 100} %`,
    );
  const compare = (what: string, a: Record<string, number>, b: Record<string, number>) => {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const before = a[k] ?? 0;
      const after = b[k] ?? 0;
      if (before !== after) problems.push(`${what} ${k}: ${before} after warm-up, ${after} at the end`);
    }
  };
  compare("resource", warm.resources, end.resources);
  compare("listeners on", warm.listeners, end.listeners);
  compare("", { "MQTT connections": warm.buses }, { "MQTT connections": end.buses });
  compare("", { "virtual-clock timers": warm.clockTimers }, { "virtual-clock timers": end.clockTimers });
  return problems.map((p) => p.trim());
}

export const mb = (bytes: number): string => (bytes / 2 ** 20).toFixed(1);
