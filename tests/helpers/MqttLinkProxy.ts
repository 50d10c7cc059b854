import net from "node:net";

/** MQTT 3.1.1 §2.2.1 control packet types the proxy looks at */
const CONNECT = 1;
const PUBLISH = 3;

/** One whole MQTT packet as it crossed the proxy. */
interface Frame {
  type: number;
  bytes: Buffer;
}

/**
 * Split a byte stream into whole MQTT packets (§2.2.3: a fixed header byte, the remaining length in 1-4
 * bytes of 7 bits), so a link is held or cut between two packets, never inside one.
 */
class FrameSplitter {
  private pending = Buffer.alloc(0);

  push(chunk: Buffer): Frame[] {
    this.pending = Buffer.concat([this.pending, chunk]);
    const frames: Frame[] = [];
    for (;;) {
      let length = 0;
      let at = 1;
      let complete = false;
      for (let shift = 0; at < this.pending.length && shift <= 21; shift += 7) {
        const byte = this.pending[at++] as number;
        length += (byte & 0x7f) << shift;
        if ((byte & 0x80) === 0) {
          complete = true;
          break;
        }
      }
      if (!complete || this.pending.length < at + length) return frames;
      frames.push({ type: (this.pending[0] as number) >> 4, bytes: this.pending.subarray(0, at + length) });
      this.pending = this.pending.subarray(at + length);
    }
  }
}

/** The topic of a PUBLISH packet (§3.3.2.1), after its fixed header. */
function topicOf(frame: Frame): string {
  let at = 1;
  while (((frame.bytes[at] as number) & 0x80) !== 0) at++;
  at++;
  const length = frame.bytes.readUInt16BE(at);
  return frame.bytes.toString("utf8", at + 2, at + 2 + length);
}

/** The client id of a CONNECT packet (§3.1.3.1): after the 10 bytes of its variable header. */
function clientIdOf(frame: Frame): string {
  let at = 1;
  while (((frame.bytes[at] as number) & 0x80) !== 0) at++;
  at += 1 + 10;
  const length = frame.bytes.readUInt16BE(at);
  return frame.bytes.toString("utf8", at + 2, at + 2 + length);
}

type Direction = "toBroker" | "toClient";

/** One client's proxied connection: its two sockets, and what each way holds back. */
class Link {
  readonly held: Record<Direction, Frame[]> = { toBroker: [], toClient: [] };
  readonly holding: Record<Direction, boolean> = { toBroker: false, toClient: false };

  constructor(
    readonly clientId: string,
    readonly client: net.Socket,
    readonly broker: net.Socket,
  ) {}

  pass(direction: Direction, frame: Frame): void {
    if (this.holding[direction]) this.held[direction].push(frame);
    else (direction === "toBroker" ? this.broker : this.client).write(frame.bytes);
  }
}

/**
 * A hold on one way of one client's link: the packets that would cross are kept back (not lost), as on a
 * stalled link (a frozen process, a Wi-Fi gone quiet) until `release`; `cut` then drops them with the
 * connection, as a link that dies does.
 */
export class LinkHold {
  constructor(
    private readonly proxy: MqttLinkProxy,
    private readonly link: Link,
    private readonly direction: Direction,
  ) {}

  /** the topics of the PUBLISH packets held back, in order */
  get topics(): string[] {
    return this.link.held[this.direction].filter((f) => f.type === PUBLISH).map(topicOf);
  }

  /** Let the held packets through, in order, and what comes after them. */
  release(): void {
    this.link.holding[this.direction] = false;
    const frames = this.link.held[this.direction].splice(0);
    for (const frame of frames) this.link.pass(this.direction, frame);
  }

  /**
   * Close both sockets of the link, dropping what is held (counted in `droppedPublishes`), and refuse this
   * client's reconnections until `MqttLinkProxy.unblock`.
   */
  cut(): void {
    this.proxy.block(this.link.clientId);
    for (const d of ["toBroker", "toClient"] as const) {
      this.proxy.droppedPublishes[d] += this.link.held[d].filter((f) => f.type === PUBLISH).length;
      this.link.held[d].length = 0;
    }
    this.link.client.destroy();
    this.link.broker.destroy();
  }
}

/**
 * A TCP proxy in front of an MQTT broker, on a random loopback port, that can stall or cut one client's link
 * (told apart by the client id of its CONNECT): for faults that need a message to be on its way when a link
 * goes, which a broker restart cannot time. Everything else passes through, packet by packet, in order.
 */
export class MqttLinkProxy {
  /** PUBLISH packets held back and then dropped by a cut, per way (they were sent and never arrive) */
  readonly droppedPublishes: Record<Direction, number> = { toBroker: 0, toClient: 0 };
  private readonly links = new Set<Link>();
  private readonly blocked = new Set<string>();
  private readonly sockets = new Set<net.Socket>();

  private constructor(
    private readonly server: net.Server,
    private readonly brokerPort: number,
  ) {}

  static async start(brokerPort: number): Promise<MqttLinkProxy> {
    const server = net.createServer();
    const proxy = new MqttLinkProxy(server, brokerPort);
    server.on("connection", (socket) => proxy.accept(socket));
    await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
    return proxy;
  }

  get port(): number {
    return (this.server.address() as net.AddressInfo).port;
  }

  /** PUBLISH packets held back right now on every link, per way */
  get heldPublishes(): number {
    let n = 0;
    for (const link of this.links)
      for (const d of ["toBroker", "toClient"] as const)
        n += link.held[d].filter((f) => f.type === PUBLISH).length;
    return n;
  }

  /** Hold one way of the link of the client whose id starts with `prefix` (connected now). */
  hold(prefix: string, direction: Direction): LinkHold {
    const link = [...this.links].find((l) => l.clientId.startsWith(prefix));
    if (!link) throw new Error(`no client ${prefix}… is connected through the proxy`);
    link.holding[direction] = true;
    return new LinkHold(this, link, direction);
  }

  block(clientId: string): void {
    this.blocked.add(clientId);
  }

  /** Let a client that was cut connect again. */
  unblock(prefix: string): void {
    for (const id of this.blocked) if (id.startsWith(prefix)) this.blocked.delete(id);
  }

  async stop(): Promise<void> {
    for (const socket of this.sockets) socket.destroy();
    await new Promise<void>((resolve) => this.server.close(() => resolve()));
  }

  private accept(client: net.Socket): void {
    client.setNoDelay(true);
    this.sockets.add(client);
    client.on("close", () => this.sockets.delete(client));
    client.on("error", () => undefined);
    const fromClient = new FrameSplitter();
    let link: Link | null = null;
    client.on("data", (chunk: Buffer) => {
      for (const frame of fromClient.push(chunk)) {
        if (link) {
          link.pass("toBroker", frame);
          continue;
        }
        const clientId = frame.type === CONNECT ? clientIdOf(frame) : "";
        if (frame.type !== CONNECT || this.blocked.has(clientId)) {
          client.destroy();
          return;
        }
        link = this.open(clientId, client);
        link.pass("toBroker", frame);
      }
    });
  }

  private open(clientId: string, client: net.Socket): Link {
    const broker = net.connect(this.brokerPort, "127.0.0.1");
    broker.setNoDelay(true);
    this.sockets.add(broker);
    const link = new Link(clientId, client, broker);
    this.links.add(link);
    const fromBroker = new FrameSplitter();
    broker.on("data", (chunk: Buffer) => {
      for (const frame of fromBroker.push(chunk)) link.pass("toClient", frame);
    });
    const close = () => {
      this.links.delete(link);
      this.sockets.delete(broker);
      client.destroy();
      broker.destroy();
    };
    broker.on("close", close);
    client.on("close", close);
    broker.on("error", () => undefined);
    return link;
  }
}
