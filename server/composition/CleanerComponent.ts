import path from "node:path";
import { roomInfo } from "../../shared/scene.js";
import { CleanerService } from "../cleaner/CleanerService.js";
import { cleanerSettingsFrom } from "../cleaner/cleanerSettingsFrom.js";
import { MapStore } from "../cleaner/MapStore.js";
import { RunJournal } from "../cleaner/RunJournal.js";
import { lampOf } from "./BlinkerComponent.js";
import { PerRobotComponent } from "./PerRobotComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/** A robot's cleaner: the session shell with its map store and run journal, on its own connection. */
export class CleanerComponent extends PerRobotComponent {
  private service: CleanerService | null = null;
  private unprobe: (() => void) | null = null;

  constructor(ctx: SystemContext, robot: FleetRobot) {
    super(ctx, robot, "cleaner");
  }

  /** the running cleaner (null before start and after stop) */
  get cleaner(): CleanerService | null {
    return this.service;
  }

  async start(): Promise<void> {
    const { config, clock, log, options } = this.ctx;
    const { robot, scene } = this.robot;
    const { bus, presence } = await this.connectAs("cleaner", "cleaner");
    const cleaner = new CleanerService({
      robotId: robot,
      room: roomInfo(scene),
      settings: cleanerSettingsFrom(config),
      bus,
      clock,
      wallClock: this.ctx.wallClock,
      logger: log.child({ component: "cleaner", robot }),
      maps: new MapStore(path.resolve(config.mapsDir), log.child({ component: "maps", robot })),
      // a run in progress is noted in DATA_DIR, so a cleaner restarted after a crash halts the robot
      journal: new RunJournal(
        path.resolve(config.dataDir),
        robot,
        log.child({ component: "journal", robot }),
      ),
      lamp: lampOf(config),
      defaultRobot: config.robotId,
      ...(options.onCleanerStep ? { onStep: options.onCleanerStep } : {}),
      ...(options.onCleanerState ? { onState: options.onCleanerState } : {}),
    });
    this.service = cleaner;
    this.unprobe = this.ctx.inFlight.addProbe(() => cleaner.pending);
    await cleaner.start();
    // Online only now, subscribed: the robot side answers this presence with what the cleaner missed.
    await presence.online(bus);
  }

  protected async halt(): Promise<void> {
    await this.service?.stop();
    this.service = null;
    this.unprobe?.();
    this.unprobe = null;
  }
}
