import { ConfigError } from "../config.js";
import { RobotResync } from "../fleet/RobotResync.js";
import { VirtualRobotAdapter } from "../robot/VirtualRobotAdapter.js";
import { PerRobotComponent } from "./PerRobotComponent.js";
import { simPortOf } from "./SimComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * The virtual robot's adapter between `ddr/{robot}/move|event` and the robot's sim (in this process, or at
 * SIM_HOST:SIM_PORT + index), and the resync that repeats the link state and sonars to a cleaner that
 * comes online later. A physical robot implements the topics itself (docs/physical-robot.md).
 */
export class RobotLinkComponent extends PerRobotComponent {
  private adapter: VirtualRobotAdapter | null = null;

  constructor(ctx: SystemContext, robot: FleetRobot) {
    super(ctx, robot, "robot");
  }

  async start(): Promise<void> {
    const { config, clock, log, inFlight, ports } = this.ctx;
    const { robot, index } = this.robot;
    const host = config.simHost === "0.0.0.0" ? "127.0.0.1" : config.simHost;
    // read now, not when built: the robot's sim, when it runs here, has just bound its port
    const port = ports.sims[robot] ?? simPortOf(this.ctx, index);
    if (port === 0)
      throw new ConfigError(
        "SIM_PORT: 0 (a random port) works only when the sim runs in the same process (ROLES=robot,sim)",
      );
    const defaultRobot = config.robotId;
    const { bus, presence } = await this.connectAs("robot", "robot");
    const logger = log.child({ component: "robot", robot });
    const adapter = new VirtualRobotAdapter({
      robotId: robot,
      defaultRobot,
      host,
      port,
      bus,
      clock,
      logger,
      inFlight,
    });
    this.adapter = adapter;
    await adapter.start();
    const linkUp = () => adapter.connected;
    await new RobotResync({ robotId: robot, bus, defaultRobot, linkUp, logger }).start();
    await presence.online(bus);
  }

  protected async halt(): Promise<void> {
    await this.adapter?.stop();
    this.adapter = null;
  }
}
