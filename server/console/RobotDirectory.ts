import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { CmdReply, LogEntry, Presence, RobotPresence } from "../../shared/messages.js";
import type { RobotState } from "../../shared/state.js";
import { topicFilter } from "../../shared/topicTable.js";
import { ROBOT_COMPONENTS, ROBOT_ID_RE, topics, type RobotComponent } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

type Waiter = (reply: CmdReply) => void;

/** How many lines of each robot's event log the console keeps for a page that opens later. */
const LOG_LINES = 200;

/**
 * The console's view of the robots: the latest retained state of each, the recent lines of their event
 * logs, the latest sensor readings, and the replies to the commands it sent, matched by command id.
 */
export class RobotDirectory {
  private readonly states = new Map<string, RobotState>();
  private readonly logs = new Map<string, LogEntry[]>();
  private readonly waiters = new Map<string, Waiter>();
  private readonly sensorWaiters = new Set<(origin: string, value: unknown) => void>();
  private readonly stateListeners = new Set<(state: RobotState) => void>();
  private readonly presence = new Map<string, RobotPresence>();
  private readonly housePresence = new Map<string, Presence>();
  temperature: number | null = null;
  clock: string | null = null;

  private readonly robots: ReadonlySet<string>;

  /**
   * `wallClock` times the waits for replies: request timeouts are about people waiting, so real time.
   * `robots` (ROBOTS) are the robots it keeps: on an external broker, whose ACL is not ours, anyone with an
   * account could make robots up, and each would stay in these maps (and the history) for good.
   */
  constructor(
    private readonly bus: MqttBus,
    private readonly wallClock: Clock,
    private readonly logger: Logger,
    robots: readonly string[],
  ) {
    this.robots = new Set(robots);
  }

  async start(): Promise<void> {
    await this.bus.subscribe(topicFilter("state"), (state, topic) => {
      if (robotOf(topic) !== state.robot) return this.logger.warn({ topic }, "a state for another robot");
      if (!this.known(state.robot, topic)) return;
      this.states.set(state.robot, state);
      for (const listener of this.stateListeners) listener(state);
    });
    await this.bus.subscribe(topicFilter("log"), (entry, topic) => {
      const robot = robotOf(topic);
      if (!robot || !this.known(robot, topic)) return;
      const lines = this.logs.get(robot) ?? [];
      lines.push(entry);
      if (lines.length > LOG_LINES) lines.splice(0, lines.length - LOG_LINES);
      this.logs.set(robot, lines);
    });
    await this.bus.subscribe(topicFilter("cmdReply"), (reply) => {
      const waiter = this.waiters.get(reply.id);
      if (!waiter) return this.logger.debug({ id: reply.id }, "reply to an unknown command");
      this.waiters.delete(reply.id);
      waiter(reply);
    });
    // Retained, and the components' last wills: who is online, per robot and house-wide.
    await this.bus.subscribe(topicFilter("presence"), (p, topic) => {
      const robot = robotOf(topic);
      const component = topic.split("/")[3] as RobotComponent;
      if (!robot || component !== p.component || !ROBOT_COMPONENTS.includes(component))
        return this.logger.warn({ topic, component: p.component }, "a presence on the wrong topic");
      if (!this.known(robot, topic)) return;
      this.presence.set(robot, { ...this.presence.get(robot), [component]: { online: p.online, at: p.at } });
    });
    await this.bus.subscribe(topicFilter("housePresence"), (p, topic) => {
      if (topic.split("/")[2] !== p.component)
        return this.logger.warn({ topic, component: p.component }, "a presence on the wrong topic");
      this.housePresence.set(p.component, p);
    });
    await this.bus.subscribe(topics.sensor("thermometer"), (r) => {
      this.temperature = r.value;
      for (const w of this.sensorWaiters) w("thermometer", r.value);
    });
    await this.bus.subscribe(topics.sensor("clock"), (r) => {
      this.clock = r.value;
      for (const w of this.sensorWaiters) w("clock", r.value);
    });
  }

  /** Whether `robot` is one of ROBOTS; a message about another is dropped (debug: there may be many). */
  private known(robot: string, topic: string): boolean {
    if (this.robots.has(robot)) return true;
    this.logger.debug({ topic }, "a message about a robot that is not one of ROBOTS");
    return false;
  }

  /** Hear every state as it arrives (the run history listens here). Returns the unsubscribe function. */
  onState(listener: (state: RobotState) => void): () => void {
    this.stateListeners.add(listener);
    return () => this.stateListeners.delete(listener);
  }

  list(): RobotState[] {
    return [...this.states.values()].sort((a, b) => a.robot.localeCompare(b.robot));
  }

  get(robot: string): RobotState | undefined {
    return this.states.get(robot);
  }

  /** which of the robot's components (cleaner, blinker, robot, sim) are online, as they last said */
  presenceOf(robot: string): RobotPresence {
    return { ...this.presence.get(robot) };
  }

  /** whether the house-wide components (console, devices) are online, as they last said */
  house(): Record<string, { online: boolean; at: number }> {
    return Object.fromEntries(
      [...this.housePresence.values()].map((p) => [p.component, { online: p.online, at: p.at }]),
    );
  }

  /** the robot's recent event log, oldest first */
  log(robot: string): LogEntry[] {
    return [...(this.logs.get(robot) ?? [])];
  }

  /** Resolves with the reply to command `id`, or null after `timeoutMs` . */
  awaitReply(id: string, timeoutMs: number): Promise<CmdReply | null> {
    return new Promise((resolve) => {
      const timer = this.wallClock.timeout(timeoutMs, () => {
        this.waiters.delete(id);
        resolve(null);
      });
      this.waiters.set(id, (reply) => {
        timer.cancel();
        resolve(reply);
      });
    });
  }

  /** Resolves true once a reading from `origin` satisfies `accept`, false after `timeoutMs` . */
  awaitReading(
    origin: "thermometer" | "clock",
    accept: (value: unknown) => boolean,
    timeoutMs: number,
  ): Promise<boolean> {
    return new Promise((resolve) => {
      const waiter = (o: string, value: unknown) => {
        if (o !== origin || !accept(value)) return;
        done(true);
      };
      const done = (ok: boolean) => {
        timer.cancel();
        this.sensorWaiters.delete(waiter);
        resolve(ok);
      };
      const timer = this.wallClock.timeout(timeoutMs, () => done(false));
      this.sensorWaiters.add(waiter);
    });
  }
}

/** `ddr/{robot}/…` → the robot id, or null when the level is not a valid id */
function robotOf(topic: string): string | null {
  const id = topic.split("/")[1] ?? "";
  return ROBOT_ID_RE.test(id) ? id : null;
}
