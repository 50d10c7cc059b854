import type { Component as Part } from "../devices/DevicesRole.js";
import { startHueLamps } from "../devices/hue/startHueLamps.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import type { SystemContext } from "./SystemContext.js";

/**
 * The Hue lamps (HUE_LIGHT for the default robot, or HUE_LIGHTS one per robot) and the embedded mock bridge
 * unless HUE_BRIDGE_URL names a real one; on a connection of the devices' account. It has no presence of
 * its own: the lamp's health is its status topic (ddr/devices/hueLamp/status).
 */
export class HueComponent extends ConnectedComponent {
  private running: Part[] = [];

  constructor(ctx: SystemContext) {
    super(ctx, "hue");
  }

  async start(): Promise<void> {
    const { config, clock, log, inFlight, ports } = this.ctx;
    const bus = await this.connect("devices");
    const lamps = await startHueLamps({ config, bus, clock, logger: log, inFlight });
    this.running = lamps.components;
    ports.hueMock = lamps.hueMockPort;
  }

  protected async halt(): Promise<void> {
    for (const part of this.running.reverse()) await part.stop();
    this.running = [];
  }
}
