import fc from "fast-check";
import { topicSchemaOf } from "../../shared/topicTable.js";
import { afterAll, beforeAll, describe, expect, it, vi } from "vitest";
import type { z } from "zod";
import { topicFamily } from "../../server/health/topicFamily.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { topicMatches } from "../../server/mqtt/topicMatches.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { topics } from "../../shared/topics.js";
import { parseJsonWith } from "../../shared/validation.js";
import { RecordingLogger } from "../helpers/RecordingLogger.js";
import { startTestSystem, TEST_PASSWORD, type TestSystem } from "../helpers/testSystem.js";
import { fuzzParams, fuzzTimeout } from "./fuzzConfig.js";
import {
  hostileBytes,
  hostileJson,
  namesField,
  nearMiss,
  prototypePolluted,
  type NearMiss,
  VALID_SETTINGS,
} from "./hostile.js";

/**
 * MQTT payloads (ARCHITECTURE §3: "a payload that fails its schema is dropped with a warning and counted,
 * never crashes the receiver") over the real embedded broker to the whole running system, on every topic
 * a component subscribes to: arbitrary bytes, arbitrary JSON and near misses of a valid payload. Every
 * subscriber whose schema refuses the payload logs one warning (naming the field, for a near miss) and
 * counts it under the topic's family in /api/health; nothing changes (the cleaner's state, the simulated
 * room); no handler fails; and a valid START still starts cleaning afterwards.
 *
 * Which subscriptions exist is read from the system itself (MqttBus.subscribe, spied), with the schemas
 * they use: a subscription added later without a payload here fails the first test.
 */
const ROBOT = "ddr";

/** One valid payload per topic a component subscribes to: the base of its near misses. */
const VALID: Array<{ topic: string; payload: () => unknown }> = [
  { topic: topics.cmd(ROBOT), payload: () => ({ cmd: "stop", id: "fuzz-1", user: "alice" }) },
  { topic: topics.cmdReply(ROBOT), payload: () => ({ id: "fuzz-1", ok: false, reason: "no" }) },
  {
    topic: topics.roomCmd(ROBOT),
    payload: () => ({ action: "carryBack", id: "fuzz-2", user: "alice" }),
  },
  {
    topic: topics.simCtrl(ROBOT),
    payload: () => ({ action: "carryBack", id: "fuzz-3", user: "alice" }),
  },
  { topic: topics.simCtrlReply(ROBOT), payload: () => ({ id: "fuzz-3", ok: false, reason: "no" }) },
  { topic: topics.move(ROBOT), payload: () => ({ move: "h", ms: 0, seq: 1 }) },
  {
    topic: topics.event(ROBOT),
    payload: () => ({ type: "collision", object: "table", seq: 3, elapsedMs: 40 }),
  },
  { topic: topics.settings(ROBOT), payload: () => VALID_SETTINGS },
  { topic: topics.state(ROBOT), payload: () => t.latest(ROBOT) },
  { topic: topics.log(ROBOT), payload: () => ({ ts: 1, level: "info", message: "hello", data: { a: 1 } }) },
  {
    topic: topics.presence(ROBOT, "cleaner"),
    payload: () => ({ component: "cleaner", online: true, at: 1 }),
  },
  { topic: topics.presence(ROBOT, "sim"), payload: () => ({ component: "sim", online: false, at: 1 }) },
  { topic: topics.housePresence("devices"), payload: () => ({ component: "devices", online: true, at: 1 }) },
  {
    topic: topics.sensor("sonar1"),
    payload: () => ({ origin: "sonar1", value: { distance: 0.5 }, ts: 1, robot: ROBOT }),
  },
  { topic: topics.sensor("sonar2"), payload: () => ({ origin: "sonar2", value: { distance: null }, ts: 1 }) },
  { topic: topics.sensor("thermometer"), payload: () => ({ origin: "thermometer", value: 21.5, ts: 1 }) },
  { topic: topics.sensor("clock"), payload: () => ({ origin: "clock", value: "10:05:00", ts: 1 }) },
  { topic: topics.ctrl("blinker"), payload: () => ({ target: "blinker", payload: "on", robot: ROBOT }) },
  { topic: topics.ctrl("hueLamp"), payload: () => ({ target: "hueLamp", payload: "off" }) },
  { topic: topics.deviceSet("thermometer"), payload: () => ({ value: 20 }) },
  { topic: topics.deviceSet("clock"), payload: () => ({ time: "10:30" }) },
  {
    topic: topics.hueLampStatus(),
    payload: () => ({ reachable: true, on: false, error: null, ts: 1, robot: ROBOT }),
  },
  { topic: topics.hueMockLinkButton(), payload: () => ({ press: true }) },
];

interface Subscription {
  filter: string;
  schema: z.ZodType;
}

let t: TestSystem;
let fuzzer: MqttBus;
const log = new RecordingLogger();
const subscriptions: Subscription[] = [];
let statesPublished = 0;

beforeAll(async () => {
  const spy = vi.spyOn(MqttBus.prototype, "subscribe");
  t = await startTestSystem({}, { logger: log, simTickMs: 250 });
  // counts the cleaner's state messages (a refused one is dropped here too, like at any subscriber)
  const counter = await t.system.connectBus("state-counter");
  await counter.subscribe(topics.state(ROBOT), () => statesPublished++);
  for (const [filter] of spy.mock.calls) subscriptions.push({ filter, schema: topicSchemaOf(filter) });
  spy.mockRestore();
  fuzzer = await t.system.connectBus("fuzzer");
  // sensors heard, robot connected and seen at the start: a valid START would now be accepted
  await t.runUntil(() => {
    const s = t.latest(ROBOT);
    return (
      s.robotConnected &&
      s.conditions.sonar1 !== null &&
      s.conditions.temperature !== null &&
      s.conditions.clock !== null
    );
  });
});

afterAll(async () => {
  await t?.stop();
});

/** What the system shows that a refused payload must leave as it was. */
function observable(): unknown {
  return {
    state: { ...t.latest(ROBOT), ts: 0 },
    world: t.system.sim?.world.snapshot(),
    states: statesPublished,
  };
}

/** The subscriptions that hear `topic` and the ones among them whose schema refuses `bytes`. */
function refusers(topic: string, bytes: Buffer): { hearing: Subscription[]; refusing: Subscription[] } {
  const hearing = subscriptions.filter((s) => topicMatches(s.filter, topic));
  const text = bytes.toString("utf8");
  return { hearing, refusing: hearing.filter((s) => !parseJsonWith(s.schema, text).ok) };
}

const DROPPED = "dropped a payload that fails its schema";

/**
 * The broker's own limit (MqttBroker maxPayloadBytes): it refuses a bigger PUBLISH by closing the
 * publisher (MQTT 3.1.1 §3.3.5), so no component ever sees one; tests/integration/broker.test.ts has that.
 */
const MAX_PAYLOAD = 64 * 1024;

/** Publish through the broker; fails (instead of hanging on a QoS 1 retry) if the broker drops the fuzzer. */
async function publish(topic: string, bytes: Buffer): Promise<void> {
  let timer: NodeJS.Timeout | undefined;
  const dropped = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new Error(`no PUBACK for ${topic} within 10 s`)), 10_000);
  });
  try {
    await Promise.race([fuzzer.publishRaw(topic, bytes), dropped]);
  } finally {
    clearTimeout(timer);
  }
}

async function publishRefused(topic: string, bytes: Buffer, miss: NearMiss | null): Promise<void> {
  const { refusing } = refusers(topic, bytes);
  const family = topicFamily(topic);
  const before = { counted: rejectedInput.snapshot().mqtt[family] ?? 0, seen: observable() };
  log.lines.length = 0;

  await publish(topic, bytes);
  await t.settle();

  const warnings = log.lines.filter((l) => l.msg === DROPPED && l.data.topic === topic);
  expect(warnings).toHaveLength(refusing.length);
  expect((rejectedInput.snapshot().mqtt[family] ?? 0) - before.counted).toBe(refusing.length);
  for (const w of warnings) {
    const error = w.data.error as string;
    expect(error.length).toBeGreaterThan(0);
    expect(error.length).toBeLessThanOrEqual(500);
    if (miss && error.length < 500) expect(namesField(error, miss), error).toBe(true);
  }
  expect(log.lines.filter((l) => l.level === "error")).toEqual([]);
  expect(prototypePolluted()).toBe(false);
  expect(observable()).toEqual(before.seen);
}

describe("MQTT payloads, fuzzed on every subscribed topic", () => {
  it("every subscription of the running system has a topic in this suite", () => {
    expect(subscriptions.length).toBeGreaterThan(15);
    const uncovered = subscriptions.filter((s) => !VALID.some((v) => topicMatches(s.filter, v.topic)));
    expect(uncovered.map((s) => s.filter)).toEqual([]);
    // and every topic here reaches someone (a stale entry would fuzz nobody)
    const unheard = VALID.filter((v) => !subscriptions.some((s) => topicMatches(s.filter, v.topic)));
    expect(unheard.map((v) => v.topic)).toEqual([]);
  });

  const RUNS = 40;
  it.each(VALID.map((v) => [v.topic, v] as const))(
    "%s: dropped, warned and counted by every subscriber it fails; nothing changes",
    async (topic, { payload }) => {
      const base = payload();
      const payloads = fc.oneof(
        hostileBytes.map((bytes) => ({ bytes, miss: null })),
        hostileJson.map((v) => ({ bytes: Buffer.from(JSON.stringify(v) ?? ""), miss: null })),
        {
          weight: 3,
          arbitrary: nearMiss(base).map((miss) => ({ bytes: Buffer.from(JSON.stringify(miss.doc)), miss })),
        },
      );
      // Refused by everyone who hears it: a payload some subscriber takes may change things, as it should.
      const refused = payloads.filter(({ bytes }) => {
        if (bytes.length > MAX_PAYLOAD) return false;
        const r = refusers(topic, bytes);
        return r.refusing.length === r.hearing.length;
      });
      await fc.assert(
        fc.asyncProperty(refused, ({ bytes, miss }) => publishRefused(topic, bytes, miss)),
        fuzzParams(RUNS),
      );
    },
    fuzzTimeout(RUNS, 300),
  );

  it("/api/health shows the counts by topic family, and a valid START still starts cleaning", async () => {
    const health = await t.api.json<{ rejected: { mqtt: Record<string, number> } }>("GET", "/api/health");
    expect(health.status).toBe(200);
    expect(health.body.rejected).toEqual(rejectedInput.snapshot());
    for (const family of ["cmd", "move", "event", "settings", "state", "sensors", "ctrl", "deviceSet"])
      expect(health.body.rejected.mqtt[family], family).toBeGreaterThan(0);

    expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
    const start = await t.api.json("POST", `/api/robots/${ROBOT}/start`);
    expect(start).toEqual({ status: 202, body: { accepted: true } });
    await t.runUntil(() => t.latest(ROBOT).phase === "cleaning" && t.latest(ROBOT).moves > 0, {
      what: "cleaning, with a move made",
    });
  });

  it(
    "odd but valid payloads on every topic, while it cleans: no handler fails, and STOP still stops it",
    async () => {
      const accepted = fc
        .constantFrom(...VALID)
        .chain(({ topic, payload }) => nearMiss(payload()).map((miss) => ({ topic, doc: miss.doc })))
        .filter(({ topic, doc }) => {
          const bytes = Buffer.from(JSON.stringify(doc));
          if (bytes.length > MAX_PAYLOAD) return false;
          const r = refusers(topic, bytes);
          return r.refusing.length < r.hearing.length;
        });
      expect((await t.api.login("admin", TEST_PASSWORD)).status).toBe(200);
      log.lines.length = 0;
      await fc.assert(
        fc.asyncProperty(accepted, async ({ topic, doc }) => {
          await publish(topic, Buffer.from(JSON.stringify(doc)));
          await t.runFor(100);
          expect(log.lines.filter((l) => l.level === "error")).toEqual([]);
        }),
        fuzzParams(RUNS * 2),
      );
      const stop = await t.api.json("POST", `/api/robots/${ROBOT}/stop`);
      expect(stop).toEqual({ status: 202, body: { accepted: true } });
      await t.runUntil(() => !["cleaning", "returning"].includes(t.latest(ROBOT).phase), { what: "stopped" });
      expect(log.lines.filter((l) => l.level === "error")).toEqual([]);
    },
    fuzzTimeout(RUNS * 2, 500),
  );
});
