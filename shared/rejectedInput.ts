/**
 * Counts of input this process refused (ARCHITECTURE §3, §7: bad input gets a clear error, changes
 * nothing, and is counted). One registry per process, like the logger's root: the receivers that refuse
 * input live in server/ and sim/, and `GET /api/health` reports what its own process refused. It lives in
 * shared/ because it depends on nothing and both sides count into it.
 */
export const REJECTED_KINDS = ["simTcp", "rest", "scene", "map"] as const;
export type RejectedKind = (typeof REJECTED_KINDS)[number];

/** What `/api/health` shows under `rejected`: MQTT payloads per topic family, the rest per kind. */
export interface RejectedCounts {
  mqtt: Record<string, number>;
  simTcp: number;
  rest: number;
  scene: number;
  map: number;
}

export class RejectedInput {
  private readonly mqttFamilies = new Map<string, number>();
  private readonly kinds = new Map<RejectedKind, number>();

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

  snapshot(): RejectedCounts {
    const mqtt = Object.fromEntries([...this.mqttFamilies].sort(([a], [b]) => a.localeCompare(b)));
    const of = (kind: RejectedKind) => this.kinds.get(kind) ?? 0;
    return { mqtt, simTcp: of("simTcp"), rest: of("rest"), scene: of("scene"), map: of("map") };
  }

  /** Every refusal so far, of any kind. */
  total(): number {
    let sum = 0;
    for (const n of this.mqttFamilies.values()) sum += n;
    for (const n of this.kinds.values()) sum += n;
    return sum;
  }
}

/** This process's registry. */
export const rejectedInput = new RejectedInput();
