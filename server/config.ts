import { z } from "zod";
import { ROBOT_ID_RE } from "../shared/topics.js";

/**
 * The whole configuration: one schema with defaults, overridden by environment variables, validated at boot.
 * `loadConfig` takes the environment as an argument; only server/main.ts passes `process.env`.
 */
export const ROLES = ["broker", "console", "cleaner", "robot", "sim", "devices"] as const;
export type Role = (typeof ROLES)[number];

const port = z.coerce
  .number({ error: "must be a port number" })
  .int("must be a whole number")
  .min(0, "must be 0-65535")
  .max(65535, "must be 0-65535");
const hhmm = z.string().regex(/^([01]\d|2[0-3]):[0-5]\d$/, 'must be a time of day "HH:MM"');
const bool = z
  .enum(["true", "false", "1", "0"], { error: "must be true or false" })
  .transform((v) => v === "true" || v === "1");
const robotIdRule = z.string().regex(ROBOT_ID_RE, "must be 1-32 lowercase letters, digits or '-'");
const commaList = (s: string) =>
  s
    .split(",")
    .map((r) => r.trim())
    .filter(Boolean);
const unique = (list: string[]) => new Set(list).size === list.length;
/** `ddr:1,ddr2:2` (or, as an override, `{ ddr: "1" }`) → which Hue light follows which robot */
const hueLights = z.preprocess(
  (v) =>
    v && typeof v === "object" && !Array.isArray(v)
      ? Object.entries(v as Record<string, unknown>)
          .map(([robot, light]) => `${robot}:${String(light)}`)
          .join(",")
      : v,
  z.string().transform((text, ctx) => {
    const map: Record<string, string> = {};
    for (const pair of commaList(text)) {
      const m = /^([a-z0-9-]{1,32}):(\d{1,4})$/.exec(pair);
      if (!m?.[1] || !m[2]) {
        ctx.addIssue({ code: "custom", message: `"${pair.slice(0, 40)}" is not robot:light, like ddr:1` });
        return z.NEVER;
      }
      if (map[m[1]] !== undefined) {
        ctx.addIssue({ code: "custom", message: `names robot ${m[1]} twice` });
        return z.NEVER;
      }
      map[m[1]] = m[2];
    }
    return map;
  }),
);

export const ConfigSchema = z.object({
  port: port.default(3000),
  host: z.string().min(1).default("0.0.0.0"),
  mqttPort: port.default(1883),
  mqttHost: z.string().min(1).default("127.0.0.1"),
  mqttUrl: z
    .url({ protocol: /^(mqtts?|wss?|tcp)$/, error: "must be a URL like mqtt://host:1883" })
    .optional(),
  mqttUsername: z.string().min(1).optional(),
  mqttPassword: z.string().min(1).optional(),
  /** TLS to an external broker (mqtts://, wss://): PEM files of the CA, and of a client certificate and key */
  mqttCa: z.string().min(1).optional(),
  mqttCert: z.string().min(1).optional(),
  mqttKey: z.string().min(1).optional(),
  /** false only for a test broker with a self-signed certificate and no MQTT_CA */
  mqttRejectUnauthorized: bool.default(true),
  simPort: port.default(8999),
  simHost: z.string().min(1).default("127.0.0.1"),
  hueMockPort: port.default(8000),
  dataDir: z.string().min(1).default("./data"),
  mapsDir: z.string().min(1).default("./maps"),
  scene: z.string().min(1).default("sim/scenes/furnished-10x10.json"),
  adminPassword: z.string().min(8, "must be at least 8 characters").optional(),
  simSpeed: z.coerce
    .number({ error: "must be a number" })
    .gt(0, "must be > 0")
    .max(1000, "must be <= 1000")
    .default(1),
  roles: z
    .string()
    .transform((s) =>
      s
        .split(",")
        .map((r) => r.trim())
        .filter(Boolean),
    )
    .pipe(
      z
        .array(z.enum(ROLES, { error: `each role must be one of ${ROLES.join(", ")}` }))
        .min(1, "names no role"),
    )
    .default([...ROLES]),
  /** virtual: the robot adapter drives the sim over TCP; physical: the robot speaks MQTT itself */
  robot: z.enum(["virtual", "physical"], { error: "must be virtual or physical" }).default("virtual"),
  /** the deployment's default robot (the console's first, the one robot-less sensors speak of); see loadConfig */
  robotId: robotIdRule.optional(),
  /** the fleet: every robot's id; unset: [ROBOT_ID] */
  robots: z
    .string()
    .transform(commaList)
    .pipe(z.array(robotIdRule).min(1, "names no robot").refine(unique, "names a robot twice"))
    .optional(),
  /** one scene file per robot in ROBOTS order, or one for all; unset: SCENE for all */
  scenes: z
    .string()
    .transform(commaList)
    .pipe(z.array(z.string().min(1)).min(1, "names no scene"))
    .optional(),
  /** which Hue light follows which robot; unset: HUE_LIGHT follows the default robot (ROBOT_ID) */
  hueLights: hueLights.optional(),
  logLevel: z.enum(["trace", "debug", "info", "warn", "error", "fatal", "silent"]).default("info"),
  /** the virtual clock's time of day at boot; unset: the real time of day */
  clockStart: hhmm.optional(),
  /** the virtual thermometer's first reading, °C */
  temperature: z.coerce.number({ error: "must be a number" }).min(-60).max(100).default(21.5),
  maxTemperature: z.coerce.number({ error: "must be a number" }).min(-60).max(100).default(25),
  windowFrom: hhmm.default("06:00"),
  windowTo: hhmm.default("23:00"),
  startDistance: z.coerce.number({ error: "must be a number" }).gt(0, "must be > 0").default(1),
  sensorTimeoutMs: z.coerce
    .number({ error: "must be a number" })
    .int()
    .min(500, "must be >= 500")
    .default(5000),
  /** a move not answered (moveDone or collision) within its own duration plus this is a lost robot */
  moveTimeoutMs: z.coerce
    .number({ error: "must be a number" })
    .int("must be a whole number")
    .min(500, "must be >= 500")
    .default(5000),
  blinkMs: z.coerce.number({ error: "must be a number" }).int().min(100, "must be >= 100").default(500),
  strategy: z.enum(["default", "seed"], { error: "must be default or seed" }).default("default"),
  useMap: bool.default(true),
  /** run recordings (DATA_DIR/recordings, docs/replay.md): keep the newest this many… */
  recordingsKeep: z.coerce
    .number({ error: "must be a number" })
    .int("must be a whole number")
    .min(0, "must be >= 0 (0: record nothing)")
    .default(200),
  /** …and at most this many MB of them */
  recordingsMaxMb: z.coerce.number({ error: "must be a number" }).gt(0, "must be > 0").default(200),
  /** the console's idle timeout: a session ends this many minutes after its last request */
  sessionIdleMinutes: z.coerce
    .number({ error: "must be a number" })
    .int("must be a whole number")
    .min(1, "must be 1-1440")
    .max(1440, "must be 1-1440")
    .default(30),
  /** a reverse proxy on this host terminates TLS: trust its X-Forwarded-For/-Proto (Secure cookies, HSTS) */
  trustProxy: bool.default(false),
  /** the host names the console answers to (DNS rebinding); unset: its local names and addresses */
  allowedHosts: z
    .string()
    .transform(commaList)
    .pipe(
      z
        .array(
          z
            .string()
            .regex(
              /^(?:[A-Za-z0-9.-]{1,253}|\[?[0-9A-Fa-f:.]{2,45}\]?)$/,
              "each must be a host name or an IP address",
            ),
        )
        .min(1, "names no host"),
    )
    .optional(),
  /** Home Assistant's MQTT discovery (docs/home-assistant.md): off unless asked for */
  haDiscovery: bool.default(false),
  haDiscoveryPrefix: z
    .string()
    .regex(/^[A-Za-z0-9_-]{1,64}$/, "must be one topic level of letters, digits, '_' or '-'")
    .default("homeassistant"),
  /** Home Assistant's account on the embedded broker (command topic only); with an external broker, its own */
  haMqttUsername: z.string().min(1).optional(),
  haMqttPassword: z.string().min(12, "must be at least 12 characters").optional(),
  /** the embedded mock Hue bridge's bind address (it runs when HUE_BRIDGE_URL is unset) */
  hueMockHost: z.string().min(1).default("127.0.0.1"),
  /** a real Hue bridge, e.g. http://192.168.1.20; unset: the embedded mock bridge on HUE_MOCK_PORT */
  hueBridgeUrl: z.url({ protocol: /^https?$/, error: "must be a URL like http://192.168.1.20" }).optional(),
  /** the whitelisted user `npm run hue:pair` printed; unset with the mock bridge: generated and whitelisted */
  hueUsername: z
    .string()
    .regex(/^[A-Za-z0-9_-]{1,80}$/, "must be the username hue:pair printed (letters, digits, - and _)")
    .optional(),
  hueLight: z
    .string()
    .regex(/^\d{1,4}$/, "must be a Hue light id like 1")
    .default("1"),
  /** the brightness the lamp is switched on with, 1-254 (Hue v1 bri) */
  hueBrightness: z.coerce
    .number({ error: "must be a number" })
    .int("must be a whole number")
    .min(1, "must be 1-254")
    .max(254, "must be 1-254")
    .default(254),
  /** where the temperature comes from: the virtual thermometer's profile, or the weather of a place */
  thermometer: z
    .enum(["constant", "ramp", "csv", "weather"], { error: "must be constant, ramp, csv or weather" })
    .default("constant"),
  /** THERMOMETER=ramp: °C per minute of (simulated) time, from TEMPERATURE; may be negative */
  thermometerRamp: z.coerce
    .number({ error: "must be a number" })
    .min(-10, "must be -10..10")
    .max(10, "must be -10..10")
    .default(0.5),
  /** THERMOMETER=csv: a file of `seconds,celsius` lines, followed from boot (linear in between) */
  thermometerCsv: z.string().min(1).optional(),
  /** THERMOMETER=weather: the place whose current temperature is used (default: Bologna) */
  weatherLatitude: z.coerce
    .number({ error: "must be a number" })
    .min(-90, "must be -90..90")
    .max(90, "must be -90..90")
    .default(44.4949),
  weatherLongitude: z.coerce
    .number({ error: "must be a number" })
    .min(-180, "must be -180..180")
    .max(180, "must be -180..180")
    .default(11.3426),
  weatherUrl: z
    .url({ protocol: /^https?$/, error: "must be a URL like https://api.open-meteo.com/v1/forecast" })
    .default("https://api.open-meteo.com/v1/forecast"),
  /** how often the weather API is asked, ms (Open-Meteo updates its current values every 15 minutes) */
  weatherPollMs: z.coerce
    .number({ error: "must be a number" })
    .int()
    .min(1000, "must be >= 1000")
    .default(600_000),
});

type ParsedConfig = z.output<typeof ConfigSchema>;
/** The validated config, with the fleet resolved: `robots` always lists every robot, `scenes` one per robot. */
export type Config = Omit<ParsedConfig, "robotId" | "robots" | "scenes"> & {
  robotId: string;
  robots: string[];
  scenes: string[];
};
export type ConfigInput = z.input<typeof ConfigSchema>;

/** env var → config key. Every variable the product reads is here, and in the README's table. */
export const ENV_VARS: Record<string, keyof Config> = {
  PORT: "port",
  HOST: "host",
  MQTT_PORT: "mqttPort",
  MQTT_HOST: "mqttHost",
  MQTT_URL: "mqttUrl",
  MQTT_USERNAME: "mqttUsername",
  MQTT_PASSWORD: "mqttPassword",
  MQTT_CA: "mqttCa",
  MQTT_CERT: "mqttCert",
  MQTT_KEY: "mqttKey",
  MQTT_REJECT_UNAUTHORIZED: "mqttRejectUnauthorized",
  SIM_PORT: "simPort",
  SIM_HOST: "simHost",
  HUE_MOCK_PORT: "hueMockPort",
  DATA_DIR: "dataDir",
  MAPS_DIR: "mapsDir",
  SCENE: "scene",
  ADMIN_PASSWORD: "adminPassword",
  SIM_SPEED: "simSpeed",
  ROLES: "roles",
  ROBOT: "robot",
  ROBOT_ID: "robotId",
  ROBOTS: "robots",
  SCENES: "scenes",
  HUE_LIGHTS: "hueLights",
  LOG_LEVEL: "logLevel",
  CLOCK_START: "clockStart",
  TEMPERATURE: "temperature",
  MAX_TEMPERATURE: "maxTemperature",
  WINDOW_FROM: "windowFrom",
  WINDOW_TO: "windowTo",
  START_DISTANCE: "startDistance",
  SENSOR_TIMEOUT_MS: "sensorTimeoutMs",
  MOVE_TIMEOUT_MS: "moveTimeoutMs",
  BLINK_MS: "blinkMs",
  STRATEGY: "strategy",
  USE_MAP: "useMap",
  RECORDINGS_KEEP: "recordingsKeep",
  RECORDINGS_MAX_MB: "recordingsMaxMb",
  SESSION_IDLE_MINUTES: "sessionIdleMinutes",
  TRUST_PROXY: "trustProxy",
  ALLOWED_HOSTS: "allowedHosts",
  HA_DISCOVERY: "haDiscovery",
  HA_DISCOVERY_PREFIX: "haDiscoveryPrefix",
  HA_MQTT_USERNAME: "haMqttUsername",
  HA_MQTT_PASSWORD: "haMqttPassword",
  HUE_MOCK_HOST: "hueMockHost",
  HUE_BRIDGE_URL: "hueBridgeUrl",
  HUE_USERNAME: "hueUsername",
  HUE_LIGHT: "hueLight",
  HUE_BRIGHTNESS: "hueBrightness",
  THERMOMETER: "thermometer",
  THERMOMETER_RAMP: "thermometerRamp",
  THERMOMETER_CSV: "thermometerCsv",
  WEATHER_LATITUDE: "weatherLatitude",
  WEATHER_LONGITUDE: "weatherLongitude",
  WEATHER_URL: "weatherUrl",
  WEATHER_POLL_MS: "weatherPollMs",
};

export class ConfigError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "ConfigError";
  }
}

/**
 * Build the config from environment variables (and programmatic overrides, which win).
 * A bad value throws ConfigError with one line naming the variable and why: `PORT: must be 0-65535 (got "99999")`.
 */
export function loadConfig(env: Record<string, string | undefined>, overrides: Partial<Config> = {}): Config {
  const raw: Record<string, unknown> = {};
  const varOf = new Map<string, string>();
  for (const [name, key] of Object.entries(ENV_VARS)) {
    const value = env[name];
    if (value !== undefined && value !== "") {
      raw[key] = value;
      varOf.set(key, name);
    }
  }
  // Overrides are already typed values; validate them through the same schema for one source of truth.
  for (const [key, value] of Object.entries(overrides)) {
    if (value === undefined) continue;
    raw[key] = Array.isArray(value) ? value.join(",") : typeof value === "boolean" ? String(value) : value;
    varOf.delete(key);
  }
  const result = ConfigSchema.safeParse(raw);
  if (!result.success) {
    const issue = result.error.issues[0];
    const key = String(issue?.path[0] ?? "");
    const name = varOf.get(key) ?? key;
    const got = raw[key] === undefined ? "" : ` (got ${JSON.stringify(raw[key])})`;
    throw new ConfigError(`${name}: ${issue?.message ?? "is invalid"}${got}`);
  }
  return resolveFleet(result.data, (key) => Object.keys(ENV_VARS).find((n) => ENV_VARS[n] === key) ?? key);
}

/**
 * The fields that depend on each other: ROBOTS defaults to [ROBOT_ID], ROBOT_ID to the first of ROBOTS
 * (else "ddr"), and must be one of them; SCENES names one scene for all or one per robot (default SCENE);
 * HUE_LIGHTS names robots of ROBOTS only.
 */
function resolveFleet(parsed: ParsedConfig, nameOf: (key: keyof Config) => string): Config {
  const robots = parsed.robots ?? [parsed.robotId ?? "ddr"];
  const robotId = parsed.robotId ?? robots[0] ?? "ddr";
  const fleet = robots.join(", ");
  if (!robots.includes(robotId))
    throw new ConfigError(`${nameOf("robotId")}: "${robotId}" is not one of ${nameOf("robots")} (${fleet})`);
  const scenes = parsed.scenes ?? [parsed.scene];
  if (scenes.length !== 1 && scenes.length !== robots.length)
    throw new ConfigError(
      `${nameOf("scenes")}: names ${scenes.length} scenes for ${robots.length} robots: give one for all or one per robot (${fleet})`,
    );
  for (const robot of Object.keys(parsed.hueLights ?? {}))
    if (!robots.includes(robot))
      throw new ConfigError(
        `${nameOf("hueLights")}: robot ${robot} is not one of ${nameOf("robots")} (${fleet})`,
      );
  return {
    ...parsed,
    robotId,
    robots,
    scenes: scenes.length === 1 ? robots.map(() => scenes[0] ?? parsed.scene) : scenes,
  };
}
