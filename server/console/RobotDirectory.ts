import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import {
  ClockReadingSchema,
  CmdReplySchema,
  ThermometerReadingSchema,
  type CmdReply,
} from "../../shared/messages.js";
import { RobotStateSchema, type RobotState } from "../../shared/state.js";
import { topics } from "../../shared/topics.js";
import type { MqttBus } from "../mqtt/MqttBus.js";

type Waiter = (reply: CmdReply) => void;

/**
 * The console's view of the robots: the latest retained state of each, the latest sensor readings, and the
 * replies to the commands it sent, matched by command id.
 */
export class RobotDirectory {
  private readonly states = new Map<string, RobotState>();
  private readonly waiters = new Map<string, Waiter>();
  private readonly sensorWaiters = new Set<(origin: string, value: unknown) => void>();
  temperature: number | null = null;
  clock: string | null = null;

  /** `wallClock` times the waits for replies: request timeouts are about people waiting, so real time */
  constructor(
    private readonly bus: MqttBus,
    private readonly wallClock: Clock,
    private readonly logger: Logger,
  ) {}

  async start(): Promise<void> {
    await this.bus.subscribe("ddr/+/state", RobotStateSchema, (state) => this.states.set(state.robot, state));
    await this.bus.subscribe("ddr/+/cmd/reply", CmdReplySchema, (reply) => {
      const waiter = this.waiters.get(reply.id);
      if (!waiter) return this.logger.debug({ id: reply.id }, "reply to an unknown command");
      this.waiters.delete(reply.id);
      waiter(reply);
    });
    await this.bus.subscribe(topics.sensor("thermometer"), ThermometerReadingSchema, (r) => {
      this.temperature = r.value;
      for (const w of this.sensorWaiters) w("thermometer", r.value);
    });
    await this.bus.subscribe(topics.sensor("clock"), ClockReadingSchema, (r) => {
      this.clock = r.value;
      for (const w of this.sensorWaiters) w("clock", r.value);
    });
  }

  list(): RobotState[] {
    return [...this.states.values()].sort((a, b) => a.robot.localeCompare(b.robot));
  }

  get(robot: string): RobotState | undefined {
    return this.states.get(robot);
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
