import { Blinker } from "../cleaner/Blinker.js";
import type { Config } from "../config.js";
import { PerRobotComponent } from "./PerRobotComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/** The lamp a robot's blinker flashes: R-BlinkHue with the virtual robot, R-BlinkLed (its own LED) with a physical one. */
export function lampOf(config: Config): "hueLamp" | "robotLed" {
  return config.robot === "physical" ? "robotLed" : "hueLamp";
}

/** A robot's blinker, on a connection (and so a presence) of its own, on the cleaner's account. */
export class BlinkerComponent extends PerRobotComponent {
  private blinker: Blinker | null = null;

  constructor(ctx: SystemContext, robot: FleetRobot) {
    super(ctx, robot, "blinker");
  }

  async start(): Promise<void> {
    const { config, clock, log } = this.ctx;
    const { robot } = this.robot;
    const { bus, presence } = await this.connectAs("blinker", "cleaner");
    this.blinker = new Blinker({
      bus,
      clock,
      logger: log.child({ component: "blinker", robot }),
      blinkMs: config.blinkMs,
      robotId: robot,
      lamp: lampOf(config),
      defaultRobot: config.robotId,
    });
    await this.blinker.start();
    await presence.online(bus);
  }

  protected halt(): void {
    this.blinker?.stop();
    this.blinker = null;
  }
}
