import { parseScene, SceneError, type Scene } from "../../shared/scene.js";
import { topics } from "../../shared/topics.js";
import { SimRunner } from "../../sim/SimRunner.js";
import { SimTcpServer } from "../../sim/SimTcpServer.js";
import { SimViewerPublisher } from "../../sim/SimViewerPublisher.js";
import { World } from "../../sim/World.js";
import { ConfigError } from "../config.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import { PerRobotComponent } from "./PerRobotComponent.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * A robot's simulated room: the runner, the TCP server of the 2018 protocol on SIM_PORT + the robot's index
 * (0: a free one, kept when the sim is replaced, so the robot adapter finds it again), and the viewer
 * stream on `ddr/{robot}/scene|sim`.
 */
export class SimComponent extends PerRobotComponent {
  private runner: SimRunner | null = null;
  private server: SimTcpServer | null = null;

  constructor(ctx: SystemContext, robot: FleetRobot) {
    super(ctx, robot, "sim");
  }

  /** the running simulation (null before start and after stop) */
  get sim(): SimRunner | null {
    return this.runner;
  }

  async start(): Promise<void> {
    const { config, clock, log, inFlight, options, ports } = this.ctx;
    const { robot, scene } = this.robot;
    const { bus, presence } = await this.connectAs("sim", "sim");
    const viewer = new SimViewerPublisher(robot, scene, bus);
    const runner = new SimRunner({
      world: new World(scene),
      clock,
      ...(options.simTickMs !== undefined ? { tickMs: options.simTickMs } : {}),
    });
    this.runner = runner;
    if (options.simSnapshots !== false) runner.onSnapshot((s) => viewer.publishSnapshot(s));
    this.server = new SimTcpServer({
      runner,
      host: config.simHost,
      port: ports.sims[robot] ?? simPortOf(this.ctx, this.robot.index),
      logger: log.child({ component: "sim", robot }),
      onFrame: (direction) => (direction === "in" ? inFlight.simIn++ : inFlight.simOut++),
    });
    runner.start();
    await answerRoomCommands(bus, robot, runner, viewer);
    const port = await this.server.start();
    ports.sims[robot] = port;
    if (this.robot.index === 0) ports.sim = port;
    this.ctx.sims.set(robot, runner);
    viewer.publishScene();
    viewer.publishSnapshot(runner.world.snapshot());
    await presence.online(bus);
  }

  protected async halt(): Promise<void> {
    if (this.ctx.sims.get(this.robot.robot) === this.runner) this.ctx.sims.delete(this.robot.robot);
    await this.server?.stop();
    this.server = null;
    this.runner?.stop();
    this.runner = null;
  }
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
  await bus.subscribe(topics.simCtrl(robot), (cmd) => {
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

/** Robot i's sim listens on SIM_PORT+i; SIM_PORT=0 gives every sim a random port. */
export function simPortOf(ctx: Pick<SystemContext, "config">, index: number): number {
  const { config } = ctx;
  if (config.simPort === 0) return 0;
  const port = config.simPort + index;
  if (port > 65535)
    throw new ConfigError(`SIM_PORT: ${config.simPort} + ${config.robots.length} robots goes past 65535`);
  return port;
}
