import { isIPv6 } from "node:net";
import type { Duplex } from "node:stream";
import type { Client } from "aedes";
import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { BrokerRefusal, RejectedInput } from "../../shared/rejectedInput.js";
import { MqttFrameMeter, type FrameLimits } from "./MqttFrameMeter.js";

export interface ConnectionGateOptions {
  clock: Clock;
  logger: Logger;
  rejected: RejectedInput;
  limits: FrameLimits;
  /** a connection not authenticated this long after it opened is closed, ms */
  preAuthMs: number;
  /** unauthenticated connections one address may hold at once; more are refused */
  maxPendingPerAddress: number;
  /** unauthenticated connections in all; past it the oldest is closed to make room */
  maxPending: number;
}

interface Pending {
  address: string;
  timer: Timer;
}

/** aedes keeps a partly received packet in its parser (mqtt-packet's buffer list) until it is whole */
interface AedesInternals {
  _parser?: { _list?: { length: number } };
}

/**
 * What a connection may do before and after it is authenticated, on the broker's side of the socket: a
 * client without credentials may hold a connection only briefly (`preAuthMs`), send only a bounded CONNECT
 * (`MqttFrameMeter`), and only a few such connections per address and in all. Every refusal closes the
 * connection and is counted by reason. Without this aedes buffers a CONNECT claiming 256 MiB until its
 * 30-second connect timeout, from anybody who can reach the port.
 *
 * The bytes are metered where aedes reads them: it pulls the connection with `read()` when it is ready
 * for more, so wrapping that one method sees every byte, copies none, and keeps the stream's own
 * backpressure (an unread socket stops at its high-water mark and TCP holds the sender).
 */
export class ConnectionGate {
  /** insertion order is age: the first is the oldest */
  private readonly pending = new Map<Duplex, Pending>();
  private readonly perAddress = new Map<string, number>();
  private readonly meters = new WeakMap<Duplex, MqttFrameMeter>();
  private readonly live = new Map<Duplex, Client | null>();

  constructor(private readonly opts: ConnectionGateOptions) {}

  /**
   * A new connection from `address`: refused (destroyed, false) when that address already holds its share
   * of unauthenticated connections; else metered from now on, and the oldest unauthenticated connection is
   * closed when there are too many in all.
   */
  admit(conn: Duplex, address: string | undefined): boolean {
    const key = addressKey(address);
    if ((this.perAddress.get(key) ?? 0) >= this.opts.maxPendingPerAddress) {
      this.refuse(conn, "unauthenticated-per-address", key);
      return false;
    }
    if (this.pending.size >= this.opts.maxPending) {
      const [oldest] = this.pending.keys();
      if (oldest) this.refuse(oldest, "unauthenticated-total", this.pending.get(oldest)?.address ?? "");
    }
    const meter = new MqttFrameMeter(this.opts.limits);
    this.meters.set(conn, meter);
    this.live.set(conn, null);
    const timer = this.opts.clock.timeout(this.opts.preAuthMs, () => this.refuse(conn, "pre-auth-time", key));
    this.pending.set(conn, { address: key, timer });
    this.perAddress.set(key, (this.perAddress.get(key) ?? 0) + 1);
    const read = conn.read.bind(conn) as (size?: number) => unknown;
    conn.read = (size?: number): unknown => {
      const chunk = read(size);
      if (!(chunk instanceof Uint8Array) || conn.destroyed) return chunk;
      const refusal = meter.feed(chunk);
      if (!refusal) return chunk;
      this.refuse(conn, refusal, key);
      return null; // dropped: the broker never parses a byte past the limit
    };
    conn.once("close", () => {
      this.settle(conn);
      this.live.delete(conn);
    });
    return true;
  }

  /** The aedes client serving `conn` (for `bufferedBytes`). */
  track(conn: Duplex, client: Client): void {
    if (this.live.has(conn)) this.live.set(conn, client);
  }

  /** `conn`'s CONNECT was accepted: only the packet size limit applies from now on. */
  authenticated(conn: Duplex): void {
    this.meters.get(conn)?.markAuthenticated();
    this.settle(conn);
  }

  /** Count a refusal the broker made itself (credentials, ACL), without closing anything here. */
  count(why: BrokerRefusal): void {
    this.opts.rejected.countBroker(why);
  }

  /** connections open and not yet authenticated */
  pendingCount(): number {
    return this.pending.size;
  }

  /**
   * Bytes received from clients and not yet parsed into packets: every open connection's read buffer plus
   * aedes's buffer of the packet it is still receiving. What an unauthenticated flood can make the broker hold.
   */
  bufferedBytes(): number {
    let sum = 0;
    for (const [conn, client] of this.live) {
      sum += conn.readableLength;
      sum += (client as AedesInternals | null)?._parser?._list?.length ?? 0;
    }
    return sum;
  }

  /** Cancel every deadline (the broker is stopping; aedes closes the connections). */
  stop(): void {
    for (const conn of [...this.pending.keys()]) this.settle(conn);
  }

  private refuse(conn: Duplex, why: BrokerRefusal, address: string): void {
    this.settle(conn);
    if (conn.destroyed) return;
    this.opts.rejected.countBroker(why);
    this.opts.logger.warn({ address, why }, "mqtt connection refused");
    conn.destroy();
  }

  private settle(conn: Duplex): void {
    const p = this.pending.get(conn);
    if (!p) return;
    p.timer.cancel();
    this.pending.delete(conn);
    const n = (this.perAddress.get(p.address) ?? 1) - 1;
    if (n > 0) this.perAddress.set(p.address, n);
    else this.perAddress.delete(p.address);
  }
}

/** IPv4 as it is (also when mapped into IPv6); IPv6 by its /64, which one host or household gets. */
function addressKey(address: string | undefined): string {
  if (!address) return "unknown";
  const v4 = /^::ffff:(\d+\.\d+\.\d+\.\d+)$/i.exec(address);
  if (v4?.[1]) return v4[1];
  if (!isIPv6(address)) return address;
  const [head = "", tail = ""] = address.split("::");
  const groups = head.split(":").filter(Boolean);
  const fill = tail ? 8 - groups.length - tail.split(":").length : 8 - groups.length;
  const full = [...groups, ...Array<string>(Math.max(0, fill)).fill("0"), ...tail.split(":").filter(Boolean)];
  return `${full.slice(0, 4).join(":")}::/64`;
}
