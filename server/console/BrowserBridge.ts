import type { Logger } from "../../shared/logger.js";
import { rejectedInput } from "../../shared/rejectedInput.js";
import { BROWSER_RETAINED_FILTERS, BROWSER_SUBSCRIBE_FILTERS } from "../../shared/topics.js";
import { MqttBroker } from "../broker/MqttBroker.js";
import { unknownRobot } from "../broker/unknownRobot.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { topicMatches } from "../mqtt/topicMatches.js";

export function retainedForBrowsers(topic: string): boolean {
  return BROWSER_RETAINED_FILTERS.some((f) => topicMatches(f, topic));
}

/** The first browser filter a topic matches: the one whose subscription passes it on (no duplicates). */
export function bridgingFilter(topic: string): string | undefined {
  return BROWSER_SUBSCRIBE_FILTERS.find((f) => topicMatches(f, topic));
}

export interface BrowserBridgeOptions {
  /** the console's connection to the external broker (its own account) */
  bus: MqttBus;
  logger: Logger;
  /** largest payload passed on to browsers, bytes (the embedded broker's limit by default) */
  maxPayloadBytes?: number;
  /**
   * the robots (ROBOTS): another robot's messages are not passed on and browsers may not subscribe to its
   * topics, as on the embedded broker; absent: any
   */
  robots?: readonly string[];
}

/**
 * Live data for browsers when the broker is external: a small aedes with no TCP listener serves MQTT over
 * WebSocket at /mqtt exactly as the embedded broker does (session cookie, read-only, the same filters and
 * payload limit, logout closes the sockets), fed one way by the console's subscription to
 * BROWSER_SUBSCRIBE_FILTERS on the external broker. Nothing flows back: a browser's publish is refused by the
 * local broker, and even if it were accepted it would have no path to the external one.
 */
export class BrowserBridge {
  readonly broker: MqttBroker;
  /** messages passed on to the local broker */
  forwarded = 0;
  /** messages not passed on: over the payload limit, or refused by the local broker */
  dropped = 0;
  /** each message is routed only after the one before it: browsers see them in the order they came */
  private queue: Promise<void> = Promise.resolve();
  private running = false;
  private readonly robots: ReadonlySet<string> | null;

  constructor(private readonly opts: BrowserBridgeOptions) {
    this.robots = opts.robots ? new Set(opts.robots) : null;
    this.broker = new MqttBroker({
      host: "127.0.0.1",
      port: 0,
      listen: false,
      logger: opts.logger.child({ part: "browser-broker" }),
      credentials: [], // no TCP listener: only browsers, who are identified by their session
      ...(opts.robots ? { robots: opts.robots } : {}),
      ...(opts.maxPayloadBytes !== undefined ? { maxPayloadBytes: opts.maxPayloadBytes } : {}),
    });
  }

  async start(): Promise<void> {
    await this.broker.start();
    this.running = true;
    const refused: string[] = [];
    for (const filter of BROWSER_SUBSCRIBE_FILTERS) {
      try {
        // Any JSON: the embedded broker does not check browser payloads either; the browser validates them.
        await this.opts.bus.subscribeUntyped(filter, (value, topic) => {
          // A topic can match two filters (robot "sensors": ddr/sensors/state); the bus calls both handlers.
          if (bridgingFilter(topic) === filter) this.forward(topic, value);
        });
      } catch (err) {
        // An external broker's ACL may deny the console some topics: the console still runs, without them.
        refused.push(filter);
        this.opts.logger.warn(
          { filter, err: (err as Error).message },
          "the external broker refused a subscription: browsers get no live data on it",
        );
      }
    }
    this.opts.logger.info(
      { filters: BROWSER_SUBSCRIBE_FILTERS.length - refused.length, refused },
      "browser bridge subscribed",
    );
  }

  async stop(): Promise<void> {
    this.running = false; // the bus outlives us by a little; what it still delivers is dropped
    await this.queue;
    await this.broker.stop();
  }

  private forward(topic: string, value: unknown): void {
    if (!this.running) return;
    // A robot not of ROBOTS, which the external broker's ACL let through: dropped and counted as the embedded
    // broker would, without a log line each (its sim snapshots may come 20 a second).
    if (this.robots && unknownRobot(topic, this.robots)) {
      this.dropped++;
      rejectedInput.countBroker("unknown-robot");
      return;
    }
    const payload = Buffer.from(JSON.stringify(value), "utf8");
    const retain = retainedForBrowsers(topic);
    this.queue = this.queue
      .then(() => this.broker.inject(topic, payload, retain))
      .then(
        () => {
          this.forwarded++;
        },
        (err: unknown) => {
          this.dropped++;
          this.opts.logger.warn(
            { topic: topic.slice(0, 100), err: (err as Error).message },
            "dropped a message for browsers",
          );
        },
      );
  }
}
