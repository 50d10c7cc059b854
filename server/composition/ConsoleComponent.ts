import path from "node:path";
import { COMMAND_REPLY_MS } from "../../shared/staleCommand.js";
import { topics } from "../../shared/topics.js";
import { runtimeSettingsFrom } from "../cleaner/cleanerSettingsFrom.js";
import { startConsoleRole, type ConsoleRole } from "../console/ConsoleRole.js";
import { recordingStoreOf } from "../replay/RecordingStore.js";
import { Presence } from "../fleet/Presence.js";
import { HomeAssistantBridge } from "../homeassistant/HomeAssistantBridge.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import { ROOT, type SystemContext } from "./SystemContext.js";

/**
 * The console: the web app and its API, the browsers' MQTT at /mqtt (from the embedded broker when it runs
 * here), its SQLite file; on the console's connection and presence (`ddr/presence/console`).
 */
export class ConsoleComponent extends ConnectedComponent {
  private role: ConsoleRole | null = null;
  private homeAssistant: HomeAssistantBridge | null = null;

  constructor(ctx: SystemContext) {
    super(ctx, "console");
  }

  async start(): Promise<void> {
    const { config, clock, log, options } = this.ctx;
    const consoleLog = log.child({ component: "console" });
    const presence = Presence.ofHouse("console", clock);
    const bus = await this.connect("console", presence);
    this.role = await startConsoleRole({
      dataDir: config.dataDir,
      ...(config.recordingsKeep > 0 ? { recordings: recordingStoreOf(config, log) } : {}),
      host: config.host,
      port: config.port,
      robotId: config.robotId,
      robots: config.robots,
      robotKind: config.robot,
      rooms: this.ctx.rooms,
      mapsDir: path.resolve(config.mapsDir),
      adminPassword: config.adminPassword,
      announce: options.announce ?? ((l: string) => consoleLog.warn(l)),
      idleMinutes: config.sessionIdleMinutes,
      trustProxy: config.trustProxy,
      ...(config.allowedHosts ? { allowedHosts: config.allowedHosts } : {}),
      sessionSecret: this.ctx.sessionSecret,
      bus,
      broker: this.ctx.broker,
      wallClock: this.ctx.wallClock,
      logger: consoleLog,
      defaults: runtimeSettingsFrom(config),
      clientDir: path.join(ROOT, "client", "dist"),
      ...(options.passwordCost ? { passwordCost: options.passwordCost } : {}),
      ...(options.wrapLoginCheck ? { wrapLoginCheck: options.wrapLoginCheck } : {}),
      health: (directory) => ({
        roles: config.roles,
        robots: directory
          .list()
          .map((s) => ({ robot: s.robot, phase: s.phase, presence: directory.presenceOf(s.robot) })),
        presence: directory.house(),
      }),
    });
    this.ctx.ports.http = this.role.port;
    // Home Assistant's discovery rides on the console's connection and robot directory (HA_DISCOVERY)
    if (config.haDiscovery) {
      this.homeAssistant = new HomeAssistantBridge({
        bus,
        directory: this.role.directory,
        robots: config.robots,
        prefix: config.haDiscoveryPrefix,
        version: this.role.version,
        wallClock: this.ctx.wallClock,
        replyTimeoutMs: COMMAND_REPLY_MS,
        logger: consoleLog.child({ part: "home-assistant" }),
      });
      await this.homeAssistant.start();
    }
    await presence.online(bus);
    consoleLog.info(
      { url: `http://localhost:${this.role.port}`, robot: topics.state(config.robotId) },
      "console ready",
    );
  }

  /** http://127.0.0.1:PORT while it runs */
  get url(): string {
    return this.role?.url ?? "";
  }

  protected async halt(): Promise<void> {
    this.homeAssistant?.stop();
    this.homeAssistant = null;
    await this.role?.stop();
    this.role = null;
  }
}
