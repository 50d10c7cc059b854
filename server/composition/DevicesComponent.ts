import { startDevicesRole, type Component as Part } from "../devices/DevicesRole.js";
import { Presence } from "../fleet/Presence.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import type { SystemContext } from "./SystemContext.js";

/** The house's thermometer and clock, on the devices' connection and presence (`ddr/presence/devices`). */
export class DevicesComponent extends ConnectedComponent {
  private running: Part[] = [];

  constructor(ctx: SystemContext) {
    super(ctx, "devices");
  }

  /** the sensors that run, by name (`thermometer`, `clock`): a fault test silences one */
  get parts(): readonly Part[] {
    return this.running;
  }

  async start(): Promise<void> {
    const { config, clock, log, inFlight } = this.ctx;
    const presence = Presence.ofHouse("devices", clock);
    const bus = await this.connect("devices", presence);
    const devices = await startDevicesRole({
      config,
      bus,
      clock,
      logger: log,
      realTimeOfDayMs: realTimeOfDayMs(),
      inFlight,
    });
    this.running = devices.components;
    await presence.online(bus);
  }

  protected async halt(): Promise<void> {
    for (const part of this.running.reverse()) await part.stop();
    this.running = [];
  }
}

/** The real local time of day, ms since midnight: the composition is where the real world enters. */
function realTimeOfDayMs(): number {
  const d = new Date();
  return ((d.getHours() * 60 + d.getMinutes()) * 60 + d.getSeconds()) * 1000;
}
