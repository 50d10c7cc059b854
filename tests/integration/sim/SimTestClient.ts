import net from "node:net";
import { FrameDecoder } from "../../../shared/protocol/FrameCodec.js";
import { parseSimEvent, type SimFrame } from "../../../shared/protocol/frames.js";
import { eventually } from "../../helpers/eventually.js";

/** A raw TCP client of the sim that records every frame it receives, as a 2018 client would see them. */
export class SimTestClient {
  readonly frames: SimFrame[] = [];
  readonly bad: string[] = [];
  closed = false;
  private readonly decoder = new FrameDecoder();

  private constructor(readonly socket: net.Socket) {
    socket.setEncoding("utf8");
    socket.setNoDelay(true);
    socket.on("data", (chunk: string) => {
      for (const r of this.decoder.push(chunk)) {
        const frame = r.ok ? parseSimEvent(r.value) : r;
        if (frame.ok) this.frames.push(frame.value);
        else this.bad.push(frame.error);
      }
    });
    socket.on("close", () => {
      this.closed = true;
    });
  }

  static connect(port: number): Promise<SimTestClient> {
    return new Promise((resolve, reject) => {
      const socket = net.createConnection({ host: "127.0.0.1", port });
      socket.once("error", reject);
      socket.once("connect", () => {
        socket.off("error", reject);
        resolve(new SimTestClient(socket));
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
}
