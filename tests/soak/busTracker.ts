import type { EventEmitter } from "node:events";
import { MqttBus } from "../../server/mqtt/MqttBus.js";

/** What one live MqttBus holds on to: listeners on its mqtt.js client, and its subscription handlers. */
export interface BusHold {
  clientListeners: number;
  handlers: number;
}

export interface BusTracker {
  /** the buses started and not yet stopped, with what each holds */
  live(): BusHold[];
  /** put MqttBus back as it was */
  restore(): void;
}

// MqttBus keeps its client and handlers private (rightly: components must not reach into them). A soak
// has to count them anyway, so it reads the two fields by name; a rename shows up here as a clear error.
interface BusInternals {
  client: EventEmitter | null;
  handlers: Map<string, unknown[]>;
}

/** Total listeners an emitter holds over all its events. */
export function listenerTotal(emitter: EventEmitter): number {
  return emitter.eventNames().reduce((sum, name) => sum + emitter.listenerCount(name), 0);
}

/**
 * Records every MqttBus this process starts (the system's components build theirs inside startSystem, out
 * of a test's reach) by wrapping MqttBus.prototype.start and stop until `restore()`.
 */
export function trackBuses(): BusTracker {
  const proto = MqttBus.prototype;
  /* eslint-disable @typescript-eslint/unbound-method -- kept to be called with each bus as `this` */
  const originalStart = proto.start;
  const originalStop = proto.stop;
  /* eslint-enable @typescript-eslint/unbound-method */
  const live = new Set<MqttBus>();
  proto.start = async function (this: MqttBus) {
    await originalStart.call(this);
    live.add(this);
  };
  proto.stop = async function (this: MqttBus) {
    live.delete(this);
    await originalStop.call(this);
  };
  return {
    live: () =>
      [...live].map((bus) => {
        const inner = bus as unknown as BusInternals;
        if (!(inner.handlers instanceof Map))
          throw new Error(
            "MqttBus no longer keeps its handlers in `handlers`: update tests/soak/busTracker.ts",
          );
        return {
          clientListeners: inner.client ? listenerTotal(inner.client) : 0,
          handlers: [...inner.handlers.values()].reduce((sum, list) => sum + list.length, 0),
        };
      }),
    restore: () => {
      proto.start = originalStart;
      proto.stop = originalStop;
    },
  };
}
