/**
 * Counts of input this process refused (ARCHITECTURE §3, §7: bad input gets a clear error, changes
 * nothing, and is counted). One registry per process, like the logger's root: the receivers that refuse
 * input live in server/ and sim/, and `GET /api/health` reports what its own process refused. It lives in
 * shared/ because it depends on nothing and both sides count into it.
 */
export const REJECTED_KINDS = ["simTcp", "rest", "scene", "map"] as const;
export type RejectedKind = (typeof REJECTED_KINDS)[number];

/**
 * Why the embedded broker refused or closed a connection, a packet or a subscription (server/broker/):
 * the first packet was not a CONNECT, a CONNECT or later packet claimed more than the size limits, a
 * connection sent too much or took too long before it was authenticated, too many unauthenticated
 * connections from one address (refused) or in total (the oldest closed), a wrong password, a publish or
 * subscription the account may not make, or one naming a robot that is not one of ROBOTS.
 */
export const BROKER_REFUSALS = [
  "not-connect-first",
  "connect-too-large",
  "packet-too-large",
  "pre-auth-bytes",
  "pre-auth-time",
  "unauthenticated-per-address",
  "unauthenticated-total",
  "bad-credentials",
  "persistent-session",
  "publish-denied",
  "subscribe-denied",
  "unknown-robot",
] as const;
export type BrokerRefusal = (typeof BROKER_REFUSALS)[number];

/** What `/api/health` shows under `rejected`: MQTT payloads per topic family, the rest per kind. */
export interface RejectedCounts {
  mqtt: Record<string, number>;
  simTcp: number;
  rest: number;
  scene: number;
  map: number;
  /** the embedded broker's refusals by reason (every reason present, 0 when none) */
  broker: Record<BrokerRefusal, number>;
}

export class RejectedInput {
  private readonly mqttFamilies = new Map<string, number>();
  private readonly kinds = new Map<RejectedKind, number>();
  private readonly broker = new Map<BrokerRefusal, number>();

  /**
   * An MQTT payload that failed its schema, by topic family (`cmd`, `sensors`, …). Families come from the
   * subscriptions' filters, which the code chooses, so a hostile topic cannot grow this map.
   */
  countMqtt(family: string): void {
    this.mqttFamilies.set(family, (this.mqttFamilies.get(family) ?? 0) + 1);
  }

  count(kind: RejectedKind): void {
    this.kinds.set(kind, (this.kinds.get(kind) ?? 0) + 1);
  }

  countBroker(why: BrokerRefusal): void {
    this.broker.set(why, (this.broker.get(why) ?? 0) + 1);
  }

  snapshot(): RejectedCounts {
    const mqtt = Object.fromEntries([...this.mqttFamilies].sort(([a], [b]) => a.localeCompare(b)));
    const of = (kind: RejectedKind) => this.kinds.get(kind) ?? 0;
    const broker = Object.fromEntries(BROKER_REFUSALS.map((why) => [why, this.broker.get(why) ?? 0]));
    return {
      mqtt,
      simTcp: of("simTcp"),
      rest: of("rest"),
      scene: of("scene"),
      map: of("map"),
      broker: broker as Record<BrokerRefusal, number>,
    };
  }

  /** Every refusal so far, of any kind. */
  total(): number {
    let sum = 0;
    for (const n of this.mqttFamilies.values()) sum += n;
    for (const n of this.kinds.values()) sum += n;
    for (const n of this.broker.values()) sum += n;
    return sum;
  }
}

/** This process's registry. */
export const rejectedInput = new RejectedInput();
