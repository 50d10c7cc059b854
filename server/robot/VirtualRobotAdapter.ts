import net from "node:net";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Move, RobotEvent, SonarReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { encodeCommand, moveToCommand } from "../../shared/protocol/commands.js";
import { FrameDecoder } from "../../shared/protocol/FrameCodec.js";
import { parseSimEvent, type SimFrame } from "../../shared/protocol/frames.js";
import { encodeHello } from "../../shared/protocol/hello.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { InFlightCounter } from "../InFlightCounter.js";
import type { RobotAdapter } from "./RobotAdapter.js";

export interface VirtualRobotAdapterOptions {
  robotId: string;
  /**
   * The deployment's default robot (ROBOT_ID; unset: robotId): its room's sonars keep the 2018 names
   * `ddr/sensors/sonarN`, any other robot's go to `ddr/{robotId}/sensors/sonarN` (shared/topics.ts `roomSonar`).
   */
  defaultRobot?: string;
  host: string;
  port: number;
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  /** first reconnect delay (clock ms), doubled after each failed try up to maxReconnectMs */
  reconnectMs?: number;
  maxReconnectMs?: number;
  inFlight?: InFlightCounter;
}

/**
 * The seed's robot adapter: translates `ddr/{robot}/move` into the virtual-robot TCP protocol and the
 * sim's events into `ddr/{robot}/event` and its room's sonar topics (`topics.roomSonar`). It speaks the
 * modern dialect: it opens with a hello and reads nothing before the sim's hello answer (until then the sim
 * talks to it as to a 2018 client). The move's seq travels as the command's `id`, which the sim echoes in
 * move-done and collision. Reconnects with backoff when the sim goes away:
 * 250 ms, doubled after every failed try up to 5 s, back to 250 ms once the sim has said `webpage-ready`
 * (a TCP connect alone proves little: a sim that accepts and hangs up must not make the adapter spin).
 * The link's changes go out as `connection` events, so the cleaner stops a run at once (`robot-lost`).
 */
export class VirtualRobotAdapter implements RobotAdapter {
  private socket: net.Socket | null = null;
  private decoder = new FrameDecoder();
  /** the sim has answered this connection's hello: its frames are the modern ones */
  private greeted = false;
  private reconnectTimer: Timer | null = null;
  /** failed tries since the link was last up: the next wait is reconnectMs × 2^failures, capped */
  private failures = 0;
  private stopped = false;
  private isConnected = false;
  /**
   * A halt arrived while the link was down. It is sent as soon as the sim is back: the robot may still be
   * running its last command (a move with ms < 0 runs until a collision), and the cleaner, which has
   * stopped the run, will not send another.
   */
  private haltPending: Move | null = null;

  constructor(private readonly opts: VirtualRobotAdapterOptions) {}

  get connected(): boolean {
    return this.isConnected;
  }

  async start(): Promise<void> {
    this.stopped = false;
    await this.opts.bus.subscribe(topics.move(this.opts.robotId), (move) => this.send(move));
    // not there yet: the socket's close logs it and schedules the next try
    await this.connect().catch(() => undefined);
  }

  async stop(): Promise<void> {
    this.stopped = true;
    this.reconnectTimer?.cancel();
    this.reconnectTimer = null;
    const socket = this.socket;
    this.socket = null;
    if (socket && !socket.destroyed) await new Promise<void>((resolve) => socket.end(() => resolve()));
    socket?.destroy();
  }

  private connect(): Promise<void> {
    const { host, port, logger } = this.opts;
    return new Promise((resolve, reject) => {
      const socket = net.createConnection({ host, port });
      socket.setEncoding("utf8");
      socket.setNoDelay(true);
      socket.once("connect", () => {
        this.socket = socket;
        this.decoder = new FrameDecoder();
        this.greeted = false;
        this.writeFrame(socket, encodeHello());
        logger.info({ host, port }, "connected to the sim");
        resolve();
      });
      socket.on("data", (chunk: string) => this.receive(chunk));
      let failure: Error | undefined;
      socket.on("error", (err) => {
        failure = err;
        reject(err); // no-op once connected
        logger.debug({ err: err.message }, "sim connection error");
      });
      // A net.Socket always closes after an error: this is the one place a reconnect is scheduled.
      socket.on("close", () => {
        if (this.socket === socket) this.socket = null;
        if (this.isConnected) {
          this.isConnected = false;
          logger.warn("lost the sim");
          this.emit({ type: "connection", connected: false });
        }
        if (!this.stopped) this.scheduleReconnect(failure);
      });
    });
  }

  private scheduleReconnect(err?: Error): void {
    if (this.stopped || this.reconnectTimer) return;
    const wait = reconnectDelay(
      this.failures,
      this.opts.reconnectMs ?? 250,
      this.opts.maxReconnectMs ?? 5000,
    );
    this.failures++;
    this.opts.logger.warn(
      { attempt: this.failures, retryInMs: wait, ...(err ? { err: err.message } : {}) },
      `sim not reachable; retrying in ${wait} ms`,
    );
    this.reconnectTimer = this.opts.clock.timeout(wait, () => {
      this.reconnectTimer = null;
      this.connect().catch(() => undefined); // the socket's close schedules the next try
    });
  }

  private send(move: Move): void {
    const socket = this.isConnected ? this.socket : null;
    if (!socket) {
      if (move.move === "h") this.haltPending = move;
      this.opts.logger.warn(
        { seq: move.seq, move: move.move },
        move.move === "h"
          ? "not connected to the sim: the halt goes out when it is back"
          : "move dropped: not connected to the sim",
      );
      return;
    }
    this.write(socket, move);
  }

  private write(socket: net.Socket, move: Move): void {
    this.writeFrame(socket, encodeCommand(moveToCommand(move)));
  }

  /** Every frame written is counted: the sim counts every frame it reads (InFlightCounter.count). */
  private writeFrame(socket: net.Socket, frame: string): void {
    if (this.opts.inFlight) this.opts.inFlight.adapterOut++;
    socket.write(frame);
  }

  private receive(chunk: string): void {
    for (const frame of this.decoder.push(chunk)) {
      if (this.opts.inFlight) this.opts.inFlight.adapterIn++;
      if (!frame.ok) {
        this.opts.logger.warn({ error: frame.error }, "bad frame from the sim");
        continue;
      }
      const event = parseSimEvent(frame.value);
      if (!event.ok) {
        this.opts.logger.warn({ error: event.error }, "unknown event from the sim");
        continue;
      }
      this.handle(event.value);
    }
  }

  private handle(event: SimFrame): void {
    if (!this.greeted) {
      if (event.type === "hello") this.greeted = true;
      else if (event.type === "error")
        this.opts.logger.warn(
          { reason: event.arg.reason },
          "the sim refused the hello: it may be a 2018 one",
        );
      return; // what a 2018 client hears, in 2018 units and names
    }
    switch (event.type) {
      case "hello":
        return;
      case "webpage-ready":
        if (!this.isConnected) {
          this.isConnected = true;
          this.failures = 0;
          const halt = this.haltPending;
          this.haltPending = null;
          if (halt && this.socket) this.write(this.socket, halt);
          this.emit({ type: "connection", connected: true });
        }
        return;
      case "sonar-activated":
        return this.sonar(event.arg.sonarName, event.arg.distance);
      case "sonar-deactivated":
        return this.sonar(event.arg.sonarName, null);
      case "collision":
        return this.emit({
          type: "collision",
          object: event.arg.objectName,
          ...(event.arg.id !== undefined ? { seq: event.arg.id } : {}),
          ...(event.arg.elapsedMs !== undefined ? { elapsedMs: event.arg.elapsedMs } : {}),
        });
      case "move-done":
        if (event.arg.id !== undefined)
          this.emit({
            type: "moveDone",
            seq: event.arg.id,
            ...(event.arg.interrupted && event.arg.elapsedMs !== undefined
              ? { elapsedMs: event.arg.elapsedMs }
              : {}),
          });
        return;
      case "error":
        this.opts.logger.warn({ reason: event.arg.reason }, "the sim refused a command");
        return;
    }
  }

  private sonar(name: string, distance: number | null): void {
    if (name !== "sonar1" && name !== "sonar2") return;
    const reading: SonarReading = {
      origin: name,
      value: { distance: distance === null ? null : Math.abs(distance) },
      ts: Math.round(this.opts.clock.now()),
      // the sonars are the sim's room's; the default robot's share the 2018 topic with any 2018 sonar, so say whose
      robot: this.opts.robotId,
    };
    const { robotId, defaultRobot } = this.opts;
    this.opts.bus.send(topics.roomSonar(robotId, defaultRobot ?? robotId, name), reading, { retain: true });
  }

  private emit(event: RobotEvent): void {
    this.opts.bus.send(topics.event(this.opts.robotId), event);
  }
}

/** The wait before reconnect try `failures + 1`: first × 2^failures, at most max. */
export function reconnectDelay(failures: number, first: number, max: number): number {
  return Math.min(first * 2 ** Math.min(failures, 30), max);
}
