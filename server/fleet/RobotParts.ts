import path from "node:path";
import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { RoomCmdSchema } from "../../shared/messages.js";
import { parseScene, roomInfo, SceneError, type Scene } from "../../shared/scene.js";
import { topics } from "../../shared/topics.js";
import { SimRunner } from "../../sim/SimRunner.js";
import { SimTcpServer } from "../../sim/SimTcpServer.js";
import { SimViewerPublisher } from "../../sim/SimViewerPublisher.js";
import { World } from "../../sim/World.js";
import type { ServiceRole } from "../broker/serviceAccounts.js";
import { Blinker } from "../cleaner/Blinker.js";
import { CleanerService, type CleanerServiceOptions } from "../cleaner/CleanerService.js";
import { MapStore } from "../cleaner/MapStore.js";
import { RunJournal } from "../cleaner/RunJournal.js";
import type { Config } from "../config.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { Traffic } from "../mqtt/Traffic.js";
import { VirtualRobotAdapter } from "../robot/VirtualRobotAdapter.js";
import { Presence } from "./Presence.js";
import { RobotResync } from "./RobotResync.js";

/** What the composition root lends the builders of one robot's components. */
export interface PartsContext {
  config: Config;
  clock: Clock;
  log: Logger;
  traffic: Traffic;
  /** a started MQTT connection on `role`'s account whose will is `presence`; the system stop closes it */
  connect(component: string, role: ServiceRole, presence: Presence): Promise<MqttBus>;
  /** register something for the system's stop (stopped in reverse order) */
  onStop(name: string, stop: () => Promise<void> | void): void;
  simTickMs?: number;
  cleanerTickMs?: number;
  onCleanerStep?: CleanerServiceOptions["onStep"];
}

/**
 * One robot of the fleet: its id and its room. The deployment's default robot is `config.robotId`: it keeps
 * the 2018 sonar and ctrl topics, the others have their own (shared/topics.ts `roomSonar`, `robotCtrl`).
 */
export interface RobotPlan {
  robot: string;
  scene: Scene;
}

/**
 * The robot's simulated room: the runner, the TCP server of the 2018 protocol on `port` (0: a free one),
 * and the viewer stream on `ddr/{robot}/scene|sim`. Resolves with what it listens on.
 */
export async function startSim(
  ctx: PartsContext,
  plan: RobotPlan,
  port: number,
): Promise<{ runner: SimRunner; port: number }> {
  const { config, clock, log, traffic } = ctx;
  const { robot, scene } = plan;
  const presence = Presence.ofRobot(robot, "sim", ctx.clock);
  const bus = await ctx.connect(`sim-${robot}`, "sim", presence);
  const viewer = new SimViewerPublisher(robot, scene, bus);
  const runner = new SimRunner({
    world: new World(scene),
    clock,
    ...(ctx.simTickMs !== undefined ? { tickMs: ctx.simTickMs } : {}),
  });
  runner.onSnapshot((s) => viewer.publishSnapshot(s));
  const server = new SimTcpServer({
    runner,
    host: config.simHost,
    port,
    logger: log.child({ component: "sim", robot }),
    onFrame: (direction) => (direction === "in" ? traffic.simIn++ : traffic.simOut++),
  });
  runner.start();
  ctx.onStop(`sim-runner-${robot}`, () => runner.stop());
  await answerRoomCommands(bus, robot, runner, viewer);
  const bound = await server.start();
  ctx.onStop(`sim-tcp-${robot}`, () => server.stop());
  viewer.publishScene();
  viewer.publishSnapshot(runner.world.snapshot());
  await presence.online(bus);
  return { runner, port: bound };
}

/**
 * The cleaner's carry-backs and room switches (shared/messages RoomCmd), answered on `ddr/{robot}/sim/ctrl/reply`.
 * A scene that fails validation is refused with the field and why, and changes nothing.
 */
async function answerRoomCommands(
  bus: MqttBus,
  robot: string,
  runner: SimRunner,
  viewer: SimViewerPublisher,
): Promise<void> {
  await bus.subscribe(topics.simCtrl(robot), RoomCmdSchema, (cmd) => {
    const answer = (ok: boolean, reason?: string) =>
      bus.send(topics.simCtrlReply(robot), { id: cmd.id, ok, ...(reason ? { reason } : {}) });
    if (cmd.action === "carryBack") {
      runner.carryBack();
      return answer(true);
    }
    let scene: Scene;
    try {
      scene = parseScene(cmd.scene, "room");
    } catch (err) {
      if (err instanceof SceneError) return answer(false, err.message);
      throw err;
    }
    viewer.publishNewScene(scene); // first, so a viewer has the room before the snapshots in it
    runner.loadScene(scene);
    return answer(true);
  });
}

/**
 * The robot's cleaner and its blinker, each on its own connection (and so with its own presence): the
 * blinker flashes the Hue lamp (virtual robot) or the robot's LED (physical) while the cleaner cleans.
 */
export async function startCleaner(ctx: PartsContext, plan: RobotPlan): Promise<CleanerService> {
  const { config, clock, log } = ctx;
  const { robot, scene } = plan;
  const defaultRobot = config.robotId;
  // R-BlinkHue with the virtual robot, R-BlinkLed (the robot's own LED) with a physical one
  const lamp = config.robot === "physical" ? "robotLed" : "hueLamp";

  const blinkerPresence = Presence.ofRobot(robot, "blinker", clock);
  const blinkerBus = await ctx.connect(`blinker-${robot}`, "cleaner", blinkerPresence);
  const blinker = new Blinker({
    bus: blinkerBus,
    clock,
    logger: log.child({ component: "blinker", robot }),
    blinkMs: config.blinkMs,
    robotId: robot,
    lamp,
    defaultRobot,
  });
  await blinker.start();
  ctx.onStop(`blinker-${robot}`, () => blinker.stop());
  await blinkerPresence.online(blinkerBus);

  const presence = Presence.ofRobot(robot, "cleaner", clock);
  const bus = await ctx.connect(`cleaner-${robot}`, "cleaner", presence);
  const cleaner = new CleanerService({
    robotId: robot,
    room: roomInfo(scene),
    settings: {
      maxTemperature: config.maxTemperature,
      window: { from: config.windowFrom, to: config.windowTo },
      startDistance: config.startDistance,
      sensorTimeoutMs: config.sensorTimeoutMs,
      strategy: config.strategy,
      useMap: config.useMap,
      // a physical robot has a front bumper only: it never backs onto a tile nobody has seen
      reverseIntoUnknown: config.robot === "virtual",
    },
    bus,
    clock,
    logger: log.child({ component: "cleaner", robot }),
    maps: new MapStore(path.resolve(config.mapsDir), log.child({ component: "maps", robot })),
    // a run in progress is noted in DATA_DIR, so a cleaner restarted after a crash halts the robot
    journal: new RunJournal(path.resolve(config.dataDir), robot, log.child({ component: "journal", robot })),
    lamp,
    defaultRobot,
    ...(ctx.cleanerTickMs !== undefined ? { tickMs: ctx.cleanerTickMs } : {}),
    ...(ctx.onCleanerStep ? { onStep: ctx.onCleanerStep } : {}),
  });
  ctx.traffic.addProbe(() => cleaner.pending);
  await cleaner.start();
  ctx.onStop(`cleaner-${robot}`, () => cleaner.stop());
  // Online only now, subscribed: the robot side answers this presence with what the cleaner missed.
  await presence.online(bus);
  return cleaner;
}

/**
 * The robot adapter between `ddr/{robot}/move|event` and the robot's sim at host:port, and the resync that
 * repeats the link state and sonars to a cleaner that comes online later.
 */
export async function startRobotLink(
  ctx: PartsContext,
  plan: RobotPlan,
  host: string,
  port: number,
): Promise<void> {
  const { clock, log, traffic } = ctx;
  const { robot } = plan;
  const defaultRobot = ctx.config.robotId;
  const presence = Presence.ofRobot(robot, "robot", clock);
  const bus = await ctx.connect(`robot-${robot}`, "robot", presence);
  const logger = log.child({ component: "robot", robot });
  const adapter = new VirtualRobotAdapter({
    robotId: robot,
    defaultRobot,
    host,
    port,
    bus,
    clock,
    logger,
    traffic,
  });
  await adapter.start();
  ctx.onStop(`robot-${robot}`, () => adapter.stop());
  const resync = new RobotResync({
    robotId: robot,
    bus,
    defaultRobot,
    linkUp: () => adapter.connected,
    logger,
  });
  await resync.start();
  await presence.online(bus);
}
