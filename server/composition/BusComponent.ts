import type { ServiceRole } from "../broker/serviceAccounts.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { ConnectedComponent } from "./ConnectedComponent.js";
import type { SystemContext } from "./SystemContext.js";

/** A bare MQTT connection for a tool or a test (System.connectBus), closed with the system. */
export class BusComponent extends ConnectedComponent {
  private started: MqttBus | null = null;

  constructor(
    ctx: SystemContext,
    private readonly client: string,
    private readonly role: ServiceRole | null,
    /** tells apart two connections of one name (as before: the broker keeps the later of one client id) */
    serial: number,
  ) {
    super(ctx, `bus-${client}-${serial}`);
  }

  /** the started connection (throws before start) */
  get bus(): MqttBus {
    if (!this.started) throw new Error(`${this.name} is not started`);
    return this.started;
  }

  async start(): Promise<void> {
    this.started = await this.connect(this.role, undefined, this.client);
  }

  protected halt(): void {
    this.started = null;
  }
}
