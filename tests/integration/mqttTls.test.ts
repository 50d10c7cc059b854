import { spawnSync } from "node:child_process";
import { mkdtemp, rm, writeFile } from "node:fs/promises";
import os from "node:os";
import path from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { ConfigError, loadConfig } from "../../server/config.js";
import { MqttBus } from "../../server/mqtt/MqttBus.js";
import { loadTlsFiles } from "../../server/mqtt/tlsFiles.js";
import { startSystem, type System } from "../../server/system.js";
import { VirtualClock } from "../../shared/clock.js";
import { silentLogger } from "../../shared/logger.js";
import type { RobotState } from "../../shared/state.js";
import {
  findExecutable,
  MOSQUITTO_MISSING,
  startMosquitto,
  type RunningMosquitto,
} from "../helpers/Mosquitto.js";
import { topics } from "../../shared/topics.js";
import { eventually } from "../helpers/eventually.js";

/** A CA and a server certificate for 127.0.0.1 signed by it, made with the openssl CLI. */
async function makeCertificates(dir: string): Promise<{ ca: string; cert: string; key: string }> {
  const file = (name: string) => path.join(dir, name);
  const run = (...args: string[]) => {
    const r = spawnSync("openssl", args, { encoding: "utf8" });
    if (r.status !== 0) throw new Error(`openssl ${args.slice(0, 2).join(" ")}: ${r.stderr}`);
  };
  const key = ["-newkey", "rsa:2048", "-nodes"];
  run(
    "req",
    "-x509",
    ...key,
    "-days",
    "2",
    "-subj",
    "/CN=ddr test CA",
    "-keyout",
    file("ca.key"),
    "-out",
    file("ca.pem"),
  );
  run("req", ...key, "-subj", "/CN=127.0.0.1", "-keyout", file("server.key"), "-out", file("server.csr"));
  await writeFile(file("ext.cnf"), "subjectAltName=IP:127.0.0.1\n");
  run(
    "x509",
    "-req",
    "-in",
    file("server.csr"),
    "-CA",
    file("ca.pem"),
    "-CAkey",
    file("ca.key"),
    "-CAcreateserial",
    "-days",
    "2",
    "-extfile",
    file("ext.cnf"),
    "-out",
    file("server.pem"),
  );
  return { ca: file("ca.pem"), cert: file("server.pem"), key: file("server.key") };
}

/**
 * MQTT_CA / MQTT_REJECT_UNAUTHORIZED against a real Mosquitto that speaks only TLS, with a certificate
 * from a CA of the test's own: refused without the CA, accepted with it, and a whole role (the cleaner)
 * publishes its state over it.
 */
describe("TLS to an external broker", () => {
  let dir = "";
  let certs: { ca: string; cert: string; key: string };
  let mosquitto: RunningMosquitto | undefined;
  let system: System | undefined;
  const buses: MqttBus[] = [];

  beforeAll(async () => {
    if (!findExecutable("mosquitto")) throw new Error(MOSQUITTO_MISSING);
    if (!findExecutable("openssl")) throw new Error("openssl is not installed: apt-get install -y openssl");
    dir = await mkdtemp(path.join(os.tmpdir(), "ddr-tls-"));
    certs = await makeCertificates(dir);
    mosquitto = await startMosquitto({ tls: { cafile: certs.ca, certfile: certs.cert, keyfile: certs.key } });
  }, 60_000);
  afterAll(async () => {
    await system?.stop();
    for (const b of buses) await b.stop();
    await mosquitto?.stop();
    if (dir) await rm(dir, { recursive: true, force: true });
  });

  const busWith = async (env: Record<string, string>) => {
    const config = loadConfig({ MQTT_URL: mosquitto?.url ?? "", ...env });
    const tls = await loadTlsFiles(config);
    const bus = new MqttBus({
      url: config.mqttUrl ?? "",
      clientId: `tls-${buses.length}`,
      logger: silentLogger,
      ...(tls ? { tls } : {}),
    });
    buses.push(bus);
    await bus.start();
    return bus;
  };

  it("refuses a broker whose certificate no known CA signed, and accepts it with MQTT_CA", async () => {
    expect(mosquitto?.url).toMatch(/^mqtts:/);
    await expect(busWith({})).rejects.toThrow(
      /cannot connect to MQTT .*(self.signed|unable to verify|certificate)/i,
    );
    const bus = await busWith({ MQTT_CA: certs.ca });
    expect(bus.connected).toBe(true);
    // MQTT_REJECT_UNAUTHORIZED=false: for a test broker only, the certificate is not checked
    expect((await busWith({ MQTT_REJECT_UNAUTHORIZED: "false" })).connected).toBe(true);
  });

  it("names the variable of a file it cannot read, and wants MQTT_CERT and MQTT_KEY together", async () => {
    const missing = path.join(dir, "nope.pem");
    await expect(loadTlsFiles(loadConfig({ MQTT_CA: missing }))).rejects.toThrow(
      new ConfigError(`MQTT_CA: cannot read ${missing} (ENOENT)`),
    );
    await expect(loadTlsFiles(loadConfig({ MQTT_CERT: certs.cert }))).rejects.toThrow(
      /^MQTT_KEY: is required with MQTT_CERT$/,
    );
  });

  it("runs a role over TLS: the cleaner's state arrives through the broker", async () => {
    const root = path.join(dir, "system");
    system = await startSystem(
      {
        roles: ["cleaner"],
        mqttUrl: mosquitto?.url,
        mqttCa: certs.ca,
        dataDir: path.join(root, "data"),
        mapsDir: path.join(root, "maps"),
        scene: "tests/integration/scenes/fleet-hall-5x5.json",
        logLevel: "silent",
      },
      { clock: new VirtualClock(0) },
    );
    const watcher = await busWith({ MQTT_CA: certs.ca });
    const states: RobotState[] = [];
    await watcher.subscribe(topics.state("ddr"), (s) => states.push(s));
    await eventually(() => states.length > 0, "the cleaner's retained state over TLS");
    expect(states[0]).toMatchObject({ robot: "ddr", room: "fleet-hall-5x5", phase: "idle" });
  });
});
