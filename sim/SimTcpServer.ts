import net from "node:net";
import type { Logger } from "../shared/logger.js";
import { rejectedInput, type RejectedInput } from "../shared/rejectedInput.js";
import { encodeFrame, FrameDecoder } from "../shared/protocol/FrameCodec.js";
import type { SimFrame } from "../shared/protocol/frames.js";
import { eventToFrame } from "./eventToFrame.js";
import { parseCommand } from "./parseCommand.js";
import type { SimRunner } from "./SimRunner.js";
import type { WorldCommand } from "./simTypes.js";

export interface SimTcpServerOptions {
  runner: SimRunner;
  host?: string;
  /** 0 picks a free port; `start()` answers the bound one */
  port: number;
  logger: Logger;
  /** a client that lets this much output pile up unread is dropped; default 1 MiB */
  maxBacklogBytes?: number;
  /** told of every frame read and written (the composition root counts traffic with it) */
  onFrame?: (direction: "in" | "out") => void;
  /** where malformed and unknown frames are counted (`/api/health`); default this process's registry */
  rejectedInput?: RejectedInput;
}

/** Longest `reason` sent back for a refused input, so an echo of hostile input stays small. */
const MAX_REASON = 300;

/**
 * The 2018 virtual-robot TCP protocol (ARCHITECTURE.md §4) in front of a SimRunner. Every client has its
 * own socket and decoder (never keyed by IP, unlike 2018), gets `webpage-ready` and the sonars that see the
 * robot on connect, and hears every World event. A malformed, unknown or refused command gets an `error`
 * frame — to its sender when the input was bad, to everyone when the World ignored it (it is an event) — and
 * the connection stays open. The runner is the caller's: `stop()` closes the sockets, not the simulation.
 */
export class SimTcpServer {
  private readonly server: net.Server;
  private readonly clients = new Set<net.Socket>();
  private readonly log: Logger;
  private unsubscribe: (() => void) | null = null;

  constructor(private readonly opts: SimTcpServerOptions) {
    this.log = opts.logger;
    this.server = net.createServer((socket) => this.accept(socket));
  }

  /** Listen; resolves with the bound port. */
  async start(): Promise<number> {
    const { host = "127.0.0.1", port } = this.opts;
    await new Promise<void>((resolve, reject) => {
      this.server.once("error", reject);
      this.server.listen(port, host, () => {
        this.server.off("error", reject);
        resolve();
      });
    });
    this.server.on("error", (err) => this.log.error({ err }, "sim tcp server error"));
    this.unsubscribe = this.opts.runner.onEvent((e) => this.broadcast(eventToFrame(e)));
    const bound = (this.server.address() as net.AddressInfo).port;
    this.log.info({ host, port: bound }, "sim listening (virtual-robot protocol)");
    return bound;
  }

  /** Stop listening and close every client socket; resolves when nothing is left open. */
  async stop(): Promise<void> {
    this.unsubscribe?.();
    this.unsubscribe = null;
    for (const socket of this.clients) socket.destroy();
    this.clients.clear();
    if (!this.server.listening) return;
    await new Promise<void>((resolve) => this.server.close(() => resolve()));
  }

  /**
   * Cut every client's connection at once, as a network failure would, and go on listening (fault tests:
   * the robot adapter must notice and reconnect). Answers how many were cut.
   */
  dropClients(): number {
    const n = this.clients.size;
    for (const socket of this.clients) socket.destroy();
    this.clients.clear();
    if (n > 0) this.log.warn({ clients: n }, "dropped every sim client");
    return n;
  }

  /** Number of connected clients. */
  clientCount(): number {
    return this.clients.size;
  }

  private accept(socket: net.Socket): void {
    const peer = `${socket.remoteAddress ?? "?"}:${socket.remotePort ?? "?"}`;
    this.clients.add(socket);
    socket.setEncoding("utf8"); // a multi-byte character split across chunks is joined by the decoder
    socket.setNoDelay(true);
    const decoder = new FrameDecoder();
    socket.on("data", (chunk: string) => {
      for (const frame of decoder.push(chunk)) {
        this.opts.onFrame?.("in");
        if (!frame.ok) {
          this.refuse(socket, frame.error);
          continue;
        }
        const cmd = parseCommand(frame.value);
        if (!cmd.ok) this.refuse(socket, cmd.error, idIn(frame.value));
        else if (!this.opts.runner.isRunning())
          this.reply(socket, "the simulation is not running", cmd.value.id);
        else this.command(socket, cmd.value);
      }
    });
    socket.on("error", (err) => this.log.debug({ peer, err: err.message }, "sim client socket error"));
    socket.on("close", () => {
      this.clients.delete(socket);
      this.log.debug({ peer, clients: this.clients.size }, "sim client left");
    });
    this.log.debug({ peer, clients: this.clients.size }, "sim client connected");
    this.send(socket, { type: "webpage-ready", arg: {} });
    const at = this.opts.runner.simTime();
    for (const s of this.opts.runner.world.sonarState()) {
      if (s.distance === null) continue;
      this.send(
        socket,
        eventToFrame({ type: "sonar", at, name: s.name, distance: s.distance, axis: s.axis }),
      );
    }
  }

  /** A command the World cannot take (it throws on what the protocol already refuses) is answered, not fatal. */
  private command(socket: net.Socket, cmd: WorldCommand): void {
    try {
      this.opts.runner.command(cmd);
    } catch (err) {
      this.log.error({ err, cmd }, "sim command failed");
      this.reply(socket, `command failed: ${(err as Error).message}`, cmd.id);
    }
  }

  /** Bad input (not JSON, not a command, wrong args): counted, then answered like any refusal. */
  private refuse(socket: net.Socket, reason: string, id?: number): void {
    (this.opts.rejectedInput ?? rejectedInput).count("simTcp");
    this.reply(socket, reason, id);
  }

  private reply(socket: net.Socket, reason: string, id?: number): void {
    this.log.debug({ reason }, "sim refused a client input");
    const idPart = id === undefined ? {} : { id };
    this.send(socket, { type: "error", arg: { reason: reason.slice(0, MAX_REASON), ...idPart } });
  }

  private broadcast(frame: SimFrame): void {
    const text = encodeFrame(frame);
    for (const socket of this.clients) this.write(socket, text);
  }

  private send(socket: net.Socket, frame: SimFrame): void {
    this.write(socket, encodeFrame(frame));
  }

  private write(socket: net.Socket, text: string): void {
    if (socket.destroyed || !socket.writable) return;
    if (socket.writableLength > (this.opts.maxBacklogBytes ?? 1024 * 1024)) {
      this.log.warn({ peer: socket.remoteAddress }, "sim client does not read; dropping it");
      socket.destroy();
      return;
    }
    this.opts.onFrame?.("out");
    socket.write(text);
  }
}

/** The id of a refused command, when it has a usable one, so the sender can tell which command failed. */
function idIn(value: unknown): number | undefined {
  const id = typeof value === "object" && value !== null ? (value as { id?: unknown }).id : undefined;
  return typeof id === "number" && Number.isSafeInteger(id) && id >= 0 ? id : undefined;
}
