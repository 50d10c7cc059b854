import type { Logger } from "../../shared/logger.js";
import { RuntimeSettingsSchema, type RuntimeSettings } from "../../shared/settings.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { Db } from "./ConsoleDatabase.js";

/**
 * The runtime settings an admin changes (`PUT /api/settings`), one set per robot: kept in SQLite so they
 * outlive a restart, and published retained on `ddr/{robot}/settings`, where the cleaner (from its next
 * START) and the blinker pick them up. A robot nobody changed runs on the configured defaults.
 */
export class SettingsStore {
  constructor(
    private readonly db: Db,
    private readonly bus: Pick<MqttBus, "publish">,
    private readonly defaults: RuntimeSettings,
    private readonly now: () => number,
    private readonly logger: Logger,
  ) {}

  /** Publish every stored set again (retained messages of the embedded broker do not survive a restart). */
  async start(): Promise<void> {
    const rows = this.db.prepare("SELECT robot, json FROM settings").all() as Array<{
      robot: string;
      json: string;
    }>;
    for (const row of rows) {
      const parsed = RuntimeSettingsSchema.safeParse(JSON.parse(row.json));
      if (!parsed.success) {
        this.logger.warn({ robot: row.robot }, "stored settings no longer valid; using the defaults");
        continue;
      }
      await this.bus.publish(topics.settings(row.robot), parsed.data, { retain: true });
    }
  }

  get(robot: string): RuntimeSettings {
    const row = this.db.prepare("SELECT json FROM settings WHERE robot = ?").get(robot) as
      { json: string } | undefined;
    if (!row) return structuredClone(this.defaults);
    const parsed = RuntimeSettingsSchema.safeParse(JSON.parse(row.json));
    return parsed.success ? parsed.data : structuredClone(this.defaults);
  }

  /** Store and publish; resolves once the broker has the retained message (QoS 1). */
  async set(robot: string, settings: RuntimeSettings, user: string): Promise<void> {
    const topic = topics.settings(robot); // validates the id before anything is written
    this.db
      .prepare(
        `INSERT INTO settings (robot, json, updated_at, updated_by) VALUES (?, ?, ?, ?)
         ON CONFLICT (robot) DO UPDATE SET json = excluded.json, updated_at = excluded.updated_at,
           updated_by = excluded.updated_by`,
      )
      .run(robot, JSON.stringify(settings), this.now(), user);
    await this.bus.publish(topic, settings, { retain: true });
    this.logger.info({ robot, user }, "settings changed");
  }
}
