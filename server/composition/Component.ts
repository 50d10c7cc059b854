/**
 * One running piece of the system (the broker, a robot's sim, cleaner, blinker or adapter, the devices, the
 * Hue lamps, the console): built from the config by server/composition/systemComponents.ts, started and
 * stopped by the Composition. `stop()` releases everything `start()` took (connections, sockets, timers),
 * also after a `start()` that failed halfway, and may be called twice.
 */
export interface Component {
  /** unique in the system: `sim-ddr`, `cleaner-ddr2`, `broker`, `console` */
  readonly name: string;
  start(): Promise<void>;
  stop(): Promise<void>;
}
