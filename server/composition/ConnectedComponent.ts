import type { ServiceRole } from "../broker/serviceAccounts.js";
import type { Presence } from "../fleet/Presence.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { Component } from "./Component.js";
import type { Connection, SystemContext } from "./SystemContext.js";

/**
 * A component on an MQTT connection of its own: `connect` opens it in `start()`, and `stop()` first runs
 * `halt()` (what start built) and then closes it, saying the component is offline.
 */
export abstract class ConnectedComponent implements Component {
  private link: Connection | null = null;

  constructor(
    protected readonly ctx: SystemContext,
    readonly name: string,
  ) {}

  abstract start(): Promise<void>;

  async stop(): Promise<void> {
    await this.halt();
    await this.link?.close();
    this.link = null;
  }

  /** stop what `start()` built, whatever part of it did start */
  protected abstract halt(): Promise<void> | void;

  /** the component's connection on `role`'s account (null: this process's own), with `presence` as will */
  protected async connect(
    role: ServiceRole | null,
    presence?: Presence,
    clientName = this.name,
  ): Promise<MqttBus> {
    this.link = await this.ctx.connect(clientName, role, presence);
    return this.link.bus;
  }
}
