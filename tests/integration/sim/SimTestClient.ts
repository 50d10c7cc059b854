import net from "node:net";
import { FrameDecoder } from "../../../shared/protocol/FrameCodec.js";
import { parseSimEvent, type SimFrame } from "../../../shared/protocol/frames.js";
import { encodeHello, type Dialect } from "../../../shared/protocol/hello.js";
import { eventually } from "../../helpers/eventually.js";

/**
 * A raw TCP client of the sim that records every frame it receives. A modern one (the default) opens with a
 * hello, as the robot adapter does, and records what follows the server's hello answer (what came before, in
 * the 2018 dialect every client hears until it has spoken, goes to `beforeHello`); a 2018 one never says
 * hello and records everything, as a 2018 client sees it.
 */
export class SimTestClient {
  readonly frames: SimFrame[] = [];
  readonly beforeHello: SimFrame[] = [];
  readonly bad: string[] = [];
  closed = false;
  /** every frame read, whatever it was (hello, before the hello, bad): for InFlightCounter bookkeeping */
  read = 0;
  private readonly decoder = new FrameDecoder();
  private greeted: boolean;

  private constructor(
    readonly socket: net.Socket,
    readonly dialect: Dialect,
  ) {
    this.greeted = dialect === "2018";
    socket.setEncoding("utf8");
    socket.setNoDelay(true);
    socket.on("data", (chunk: string) => {
      for (const r of this.decoder.push(chunk)) {
        this.read++;
        const frame = r.ok ? parseSimEvent(r.value) : r;
        if (!frame.ok) this.bad.push(frame.error);
        else if (this.greeted) this.frames.push(frame.value);
        else if (frame.value.type === "hello") this.greeted = true;
        else this.beforeHello.push(frame.value);
      }
    });
    socket.on("close", () => {
      this.closed = true;
    });
  }

  static connect(port: number, dialect: Dialect = "modern"): Promise<SimTestClient> {
    return new Promise((resolve, reject) => {
      const socket = net.createConnection({ host: "127.0.0.1", port });
      socket.once("error", reject);
      socket.once("connect", () => {
        socket.off("error", reject);
        if (dialect === "modern") socket.write(encodeHello());
        resolve(new SimTestClient(socket, dialect));
      });
    });
  }

  send(text: string): Promise<void> {
    return new Promise((resolve, reject) =>
      this.socket.write(text, (err) => (err ? reject(err) : resolve())),
    );
  }

  /** One write per character, each flushed and followed by a turn of the event loop. */
  async sendByteByByte(text: string): Promise<void> {
    for (const ch of text) {
      await this.send(ch);
      await new Promise((resolve) => setImmediate(resolve));
    }
  }

  /** The frames of one type received so far. */
  of<T extends SimFrame["type"]>(type: T): Array<Extract<SimFrame, { type: T }>> {
    return this.frames.filter((f): f is Extract<SimFrame, { type: T }> => f.type === type);
  }

  /** Wait until a frame of `type` matching `match` has arrived; returns it. */
  async waitFor<T extends SimFrame["type"]>(
    type: T,
    match: (f: Extract<SimFrame, { type: T }>) => boolean = () => true,
  ): Promise<Extract<SimFrame, { type: T }>> {
    let found: Extract<SimFrame, { type: T }> | undefined;
    await eventually(() => (found = this.of(type).find(match)) !== undefined, `a ${type} frame`);
    return found as Extract<SimFrame, { type: T }>;
  }

  close(): void {
    this.socket.destroy();
  }

  /**
   * Half-close and wait for the server to close its side: every frame the server wrote before it saw the
   * end has been read by then, so none is left "on its way" (InFlightCounter.count) at a dead socket.
   */
  drainAndClose(): Promise<void> {
    return new Promise((resolve) => {
      if (this.closed) return resolve();
      this.socket.once("close", () => resolve());
      this.socket.end();
    });
  }
}
