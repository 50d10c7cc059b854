import type { Clock } from "../shared/clock.js";
import type { SimRunner } from "../sim/SimRunner.js";
import type { ServiceRole } from "./broker/serviceAccounts.js";
import { BlinkerComponent } from "./composition/BlinkerComponent.js";
import { BrokerComponent } from "./composition/BrokerComponent.js";
import { BusComponent } from "./composition/BusComponent.js";
import { CleanerComponent } from "./composition/CleanerComponent.js";
import { buildComponents, house, perRobot, type ComponentLine } from "./composition/ComponentList.js";
import { Composition } from "./composition/Composition.js";
import { ConsoleComponent } from "./composition/ConsoleComponent.js";
import { DevicesComponent } from "./composition/DevicesComponent.js";
import { HueComponent } from "./composition/HueComponent.js";
import { RobotLinkComponent } from "./composition/RobotLinkComponent.js";
import { RecorderComponent } from "./composition/RecorderComponent.js";
import { SimComponent } from "./composition/SimComponent.js";
import {
  createSystemContext,
  type SystemContext,
  type SystemOptions,
  type SystemPorts,
} from "./composition/SystemContext.js";
import { loadConfig, type Config } from "./config.js";
import type { MqttBus } from "./mqtt/MqttBus.js";
import type { InFlightCounter } from "./InFlightCounter.js";

export type { SystemOptions } from "./composition/SystemContext.js";

/**
 * What runs, in start order (stopped in reverse): a component needs the ones above it (the broker first,
 * each robot's sim before its adapter, the console last). To add a component, add its line; a `null` from
 * `make` means it does not run in this configuration.
 */
export const SYSTEM: readonly ComponentLine[] = [
  house("broker", (ctx) => (ctx.config.mqttUrl ? null : new BrokerComponent(ctx))),
  perRobot("sim", (ctx, robot) => new SimComponent(ctx, robot)),
  // every run of a simulated robot is recorded where its sim runs; a physical robot's as it reported it,
  // where its cleaner runs (docs/replay.md)
  perRobot("sim", (ctx, robot) =>
    ctx.config.recordingsKeep > 0 && ctx.config.robot === "virtual"
      ? new RecorderComponent(ctx, robot)
      : null,
  ),
  perRobot("cleaner", (ctx, robot) =>
    ctx.config.recordingsKeep > 0 && ctx.config.robot === "physical"
      ? new RecorderComponent(ctx, robot)
      : null,
  ),
  house("devices", (ctx) => new DevicesComponent(ctx)),
  house("devices", (ctx) => new HueComponent(ctx)),
  perRobot("cleaner", (ctx, robot) => new BlinkerComponent(ctx, robot)),
  perRobot("cleaner", (ctx, robot) => new CleanerComponent(ctx, robot)),
  // a physical robot implements ddr/{robot}/move and ddr/{robot}/event itself (docs/physical-robot.md)
  perRobot("robot", (ctx, robot) =>
    ctx.config.robot === "virtual" ? new RobotLinkComponent(ctx, robot) : null,
  ),
  house("console", (ctx) => new ConsoleComponent(ctx)),
];

export interface System {
  config: Config;
  clock: Clock;
  /** http://127.0.0.1:PORT of the console, when this process runs it */
  readonly url: string;
  /** `sim`: the first robot's sim port; `sims`: every robot's whose sim runs here */
  ports: SystemPorts;
  /** messages on their way between this process's components (tests move virtual time only at 0) */
  inFlight: InFlightCounter;
  /** the first robot's sim, when this process runs the sims */
  readonly sim: SimRunner | null;
  /** every robot's sim that runs in this process, by robot id */
  sims: ReadonlyMap<string, SimRunner>;
  /** the running components, by name: add, replace or remove one while the system runs */
  components: Composition;
  /** what the components are built from (one more: `buildComponents(SYSTEM, context, robot)`) */
  context: SystemContext;
  /**
   * A new started MQTT connection, closed by stop() (tools and tests): with `as`, that role's account (and
   * its publish rights); without, an account of this process only (any topic; never written to disk).
   */
  connectBus(component: string, as?: ServiceRole): Promise<MqttBus>;
  /** stops every component, the last started first, and leaves no timer, socket or connection behind */
  stop(): Promise<void>;
}

/** bootSystem with the config's defaults under `overrides` (tests and tools; main.ts reads the env). */
export async function startSystem(
  overrides: Partial<Config> = {},
  options: SystemOptions = {},
): Promise<System> {
  return bootSystem(loadConfig({}, overrides), options);
}

/**
 * The composition root: builds the components of SYSTEM that the config's roles run, from the validated
 * config, and starts them in order; a failed start stops what had started.
 */
export async function bootSystem(config: Config, options: SystemOptions = {}): Promise<System> {
  const context = await createSystemContext(config, options);
  const components = new Composition(context.log);
  try {
    for (const component of buildComponents(SYSTEM, context)) await components.add(component);
  } catch (err) {
    await components.stop();
    throw err;
  }
  let buses = 0;
  return {
    config,
    clock: context.clock,
    get url() {
      return components.get("console", ConsoleComponent)?.url ?? "";
    },
    ports: context.ports,
    inFlight: context.inFlight,
    get sim() {
      return context.sims.get(config.robots[0] ?? config.robotId) ?? null;
    },
    sims: context.sims,
    components,
    context,
    connectBus: async (component, as) => {
      const bus = new BusComponent(context, component, as ?? null, ++buses);
      await components.add(bus);
      return bus.bus;
    },
    stop: () => components.stop(),
  };
}
