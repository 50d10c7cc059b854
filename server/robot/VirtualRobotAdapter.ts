import net from "node:net";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { MoveSchema, type Move, type RobotEvent, type SonarReading } from "../../shared/messages.js";
import { topics } from "../../shared/topics.js";
import { FrameDecoder } from "../../sim/FrameCodec.js";
import { encodeCommand, moveToCommand, parseSimEvent, type SimFrame } from "../../sim/protocol.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { Traffic } from "../mqtt/Traffic.js";
import type { RobotAdapter } from "./RobotAdapter.js";

export interface VirtualRobotAdapterOptions {
  robotId: string;
  host: string;
  port: number;
  bus: MqttBus;
  clock: Clock;
  logger: Logger;
  /** first reconnect delay, doubled up to maxReconnectMs */
  reconnectMs?: number;
  maxReconnectMs?: number;
  traffic?: Traffic;
}

/**
 * The seed's robot adapter: translates `ddr/{robot}/move` into the 2018 virtual-robot TCP protocol and the
 * sim's events into `ddr/{robot}/event` and `ddr/sensors/sonarN`. The move's seq travels as the command's
 * `id`, which the sim echoes in move-done and collision. Reconnects with backoff when the sim goes away.
 */
export class VirtualRobotAdapter implements RobotAdapter {
  private socket: net.Socket | null = null;
  private decoder = new FrameDecoder();
  private reconnectTimer: Timer | null = null;
  private delay: number;
  private stopped = false;
  private isConnected = false;

  constructor(private readonly opts: VirtualRobotAdapterOptions) {
    this.delay = opts.reconnectMs ?? 250;
  }

  get connected(): boolean {
    return this.isConnected;
  }

  async start(): Promise<void> {
    this.stopped = false;
    await this.opts.bus.subscribe(topics.move(this.opts.robotId), MoveSchema, (move) => this.send(move));
    await this.connect().catch((err: unknown) => {
      this.opts.logger.warn({ err: (err as Error).message }, "sim not reachable yet; retrying");
      this.scheduleReconnect();
    });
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
        this.delay = this.opts.reconnectMs ?? 250;
        logger.info({ host, port }, "connected to the sim");
        resolve();
      });
      socket.on("data", (chunk: string) => this.receive(chunk));
      socket.on("error", (err) => {
        if (!this.isConnected) reject(err);
        logger.warn({ err: err.message }, "sim connection error");
      });
      socket.on("close", () => {
        if (this.socket === socket) this.socket = null;
        if (this.isConnected) {
          this.isConnected = false;
          logger.warn("lost the sim");
          this.emit({ type: "connection", connected: false });
        }
        if (!this.stopped) this.scheduleReconnect();
      });
    });
  }

  private scheduleReconnect(): void {
    if (this.stopped || this.reconnectTimer) return;
    const wait = this.delay;
    this.delay = Math.min(this.delay * 2, this.opts.maxReconnectMs ?? 5000);
    this.reconnectTimer = this.opts.clock.timeout(wait, () => {
      this.reconnectTimer = null;
      this.connect().catch(() => this.scheduleReconnect());
    });
  }

  private send(move: Move): void {
    const socket = this.socket;
    if (!socket) {
      this.opts.logger.warn({ seq: move.seq }, "move dropped: not connected to the sim");
      return;
    }
    if (this.opts.traffic) this.opts.traffic.adapterOut++;
    socket.write(encodeCommand(moveToCommand(move)));
  }

  private receive(chunk: string): void {
    for (const frame of this.decoder.push(chunk)) {
      if (this.opts.traffic) this.opts.traffic.adapterIn++;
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
    switch (event.type) {
      case "webpage-ready":
        if (!this.isConnected) {
          this.isConnected = true;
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
        if (event.arg.id !== undefined) this.emit({ type: "moveDone", seq: event.arg.id });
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
    };
    this.opts.bus.send(topics.sensor(name), reading, { retain: true });
  }

  private emit(event: RobotEvent): void {
    this.opts.bus.send(topics.event(this.opts.robotId), event);
  }
}
