import type { RobotComponent } from "../../shared/topics.js";
import type { ServiceRole } from "../broker/serviceAccounts.js";
import { Presence } from "../fleet/Presence.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * A component of one robot of the fleet (its sim, adapter, cleaner, blinker, recorder), on a connection of
 * its own: named `{kind}-{robot}`, so two robots' components of one kind tell apart in the logs and the broker.
 */
export abstract class PerRobotComponent extends ConnectedComponent {
  constructor(
    ctx: SystemContext,
    protected readonly robot: FleetRobot,
    kind: string,
  ) {
    super(ctx, `${kind}-${robot.robot}`);
  }

  /**
   * The connection on `role`'s account, whose last will says the robot's `component` is offline, and that
   * presence, to say `online` once the component has started.
   */
  protected async connectAs(
    component: RobotComponent,
    role: ServiceRole,
  ): Promise<{ bus: MqttBus; presence: Presence }> {
    const presence = Presence.ofRobot(this.robot.robot, component, this.ctx.clock);
    return { bus: await this.connect(role, presence), presence };
  }
}
