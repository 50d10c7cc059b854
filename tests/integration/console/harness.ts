import { readFileSync } from "node:fs";
import { mkdtemp, rm } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import mqtt, { type MqttClient } from "mqtt";
import WebSocket from "ws";
import { VirtualClock } from "../../../shared/clock.js";
import type { Config } from "../../../server/config.js";
import { startSystem, type System, type SystemOptions } from "../../../server/system.js";
import { ApiClient } from "../../helpers/ApiClient.js";
import { CHEAP_SCRYPT } from "../../helpers/cheapScrypt.js";

export const ADMIN_PASSWORD = "console-admin-pw";

/** The console's wall clock in these tests: a VirtualClock near a real date, moved only by the test. */
export const WALL_START = Date.UTC(2026, 0, 15, 9, 0, 0);

export interface ConsoleSystem {
  system: System;
  /** the console's time for people: idle timeout, login limits, reply waits, history dates */
  wall: VirtualClock;
  /** the components' time (the sim, the cleaner, the devices) */
  clock: VirtualClock;
  dataDir: string;
  url: string;
  wsUrl: string;
  client(): ApiClient;
  /** a new client logged in as `name` (admin by default) */
  login(name?: string, password?: string): Promise<ApiClient>;
  /** the generated per-role MQTT accounts (DATA_DIR/secrets.json) */
  account(role: "console" | "cleaner" | "robot" | "sim" | "devices"): { username: string; password: string };
  /** boot again on the same DATA_DIR (a restart), keeping the wall clock */
  restart(): Promise<void>;
  stop(): Promise<void>;
}

const base = (dataDir: string, mapsDir: string): Partial<Config> => ({
  port: 0,
  host: "127.0.0.1",
  mqttPort: 0,
  simPort: 0,
  hueMockPort: 0,
  dataDir,
  mapsDir,
  adminPassword: ADMIN_PASSWORD,
  clockStart: "10:00",
  logLevel: "silent",
  scene: "sim/scenes/empty-8x8.json",
});

/**
 * The whole system in-process on random ports (real broker with its per-role accounts, real HTTP), the
 * components on a VirtualClock that these tests never move, and the console's wall clock a VirtualClock
 * they move to expire windows and sessions: no sleeping.
 */
export async function startConsoleSystem(
  overrides: Partial<Config> = {},
  options: Pick<SystemOptions, "wrapLoginCheck"> = {},
): Promise<ConsoleSystem> {
  const root = await mkdtemp(path.join(os.tmpdir(), "ddr-console-"));
  const dataDir = path.join(root, "data");
  const mapsDir = path.join(root, "maps");
  const wall = new VirtualClock(WALL_START);
  const clock = new VirtualClock(0);
  const boot = () =>
    startSystem(
      { ...base(dataDir, mapsDir), ...overrides },
      {
        clock,
        wallClock: wall,
        passwordCost: CHEAP_SCRYPT,
        ...options,
      },
    );
  let system = await boot();
  const t: ConsoleSystem = {
    get system() {
      return system;
    },
    wall,
    clock,
    dataDir,
    get url() {
      return system.url;
    },
    get wsUrl() {
      return `${system.url.replace("http", "ws")}/mqtt`;
    },
    client: () => new ApiClient(system.url),
    login: async (name = "admin", password = ADMIN_PASSWORD) => {
      const api = new ApiClient(system.url);
      const res = await api.login(name, password);
      if (res.status !== 200) throw new Error(`login ${name} → ${res.status}`);
      return api;
    },
    account: (role) => {
      const secrets = JSON.parse(readFileSync(path.join(dataDir, "secrets.json"), "utf8")) as {
        services: Record<string, { username: string; password: string }>;
      };
      const account = secrets.services[role];
      if (!account) throw new Error(`no ${role} account in secrets.json`);
      return account;
    },
    restart: async () => {
      await system.stop();
      system = await boot();
    },
    stop: async () => {
      await system.stop();
      await rm(root, { recursive: true, force: true });
    },
  };
  return t;
}

/** Connect an MQTT client; rejects when the broker refuses (CONNACK error, HTTP 401 on the upgrade). */
export function connectMqtt(url: string, opts: mqtt.IClientOptions = {}): Promise<MqttClient> {
  return new Promise((resolve, reject) => {
    const c = mqtt.connect(url, { protocolVersion: 4, reconnectPeriod: 0, connectTimeout: 5000, ...opts });
    c.once("connect", () => resolve(c));
    const fail = (err: Error) => {
      c.end(true);
      reject(err);
    };
    c.once("error", fail);
    c.once("close", () => fail(new Error("connection closed before CONNACK")));
  });
}

/** A browser's MQTT over WebSocket: the session cookie, and the Origin a browser sends. */
export function browserMqtt(t: ConsoleSystem, api: ApiClient, origin = t.url): Promise<MqttClient> {
  return connectMqtt(t.wsUrl, { wsOptions: { headers: { cookie: api.cookieHeader(), origin } } });
}

/** Resolves when the client's connection closes. */
export function closed(client: MqttClient): Promise<void> {
  return new Promise((resolve) => {
    if (!client.connected) return resolve();
    client.once("close", () => resolve());
  });
}

/** The HTTP status the WebSocket upgrade at /mqtt gets (101 when accepted). */
export function upgradeStatus(url: string, headers: Record<string, string>): Promise<number> {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, "mqtt", { headers });
    ws.once("open", () => {
      ws.terminate();
      resolve(101);
    });
    ws.once("unexpected-response", (_req, res) => {
      resolve(res.statusCode ?? 0);
      ws.terminate();
    });
    ws.once("error", (err) => reject(err));
  });
}
