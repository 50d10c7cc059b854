import { readFile } from "node:fs/promises";
import path from "node:path";
import { ConfigError, type Config } from "../config.js";
import type { MqttBusOptions } from "./MqttBus.js";

/**
 * MQTT_CA, MQTT_CERT and MQTT_KEY read once at boot, for every connection of the process; undefined when
 * none is set and certificates are checked as usual. A file that cannot be read is a ConfigError naming it.
 */
export async function loadTlsFiles(config: Config): Promise<MqttBusOptions["tls"]> {
  const { mqttCa, mqttCert, mqttKey, mqttRejectUnauthorized } = config;
  if (!mqttCa && !mqttCert && !mqttKey && mqttRejectUnauthorized) return undefined;
  if (Boolean(mqttCert) !== Boolean(mqttKey))
    throw new ConfigError(
      `${mqttCert ? "MQTT_KEY" : "MQTT_CERT"}: is required with ${mqttCert ? "MQTT_CERT" : "MQTT_KEY"}`,
    );
  const read = async (name: string, file: string | undefined) => {
    if (!file) return undefined;
    const full = path.resolve(file);
    try {
      return await readFile(full);
    } catch (err) {
      throw new ConfigError(
        `${name}: cannot read ${full} (${(err as NodeJS.ErrnoException).code ?? "error"})`,
      );
    }
  };
  const ca = await read("MQTT_CA", mqttCa);
  const cert = await read("MQTT_CERT", mqttCert);
  const key = await read("MQTT_KEY", mqttKey);
  return {
    ...(ca ? { ca } : {}),
    ...(cert ? { cert } : {}),
    ...(key ? { key } : {}),
    rejectUnauthorized: mqttRejectUnauthorized,
  };
}
