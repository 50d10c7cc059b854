import { MqttBroker } from "../broker/MqttBroker.js";
import type { Component } from "./Component.js";
import type { SystemContext } from "./SystemContext.js";

/** The embedded MQTT broker (ROLES has broker and MQTT_URL is unset): every role's account, with its ACL. */
export class BrokerComponent implements Component {
  readonly name = "broker";
  private broker: MqttBroker | null = null;

  constructor(private readonly ctx: SystemContext) {}

  async start(): Promise<void> {
    const { config, log, inFlight, mqtt } = this.ctx;
    const broker = new MqttBroker({
      host: config.mqttHost,
      port: config.mqttPort,
      logger: log.child({ component: "broker" }),
      credentials: mqtt.accounts,
      robots: config.robots,
      inFlight: { counter: inFlight, tracked: (id) => mqtt.ownClient(id) },
    });
    this.broker = broker;
    this.ctx.ports.mqtt = await broker.start();
    this.ctx.broker = broker;
  }

  async stop(): Promise<void> {
    if (this.ctx.broker === this.broker) this.ctx.broker = null;
    await this.broker?.stop();
    this.broker = null;
  }
}
