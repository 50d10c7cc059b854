/** Why the meter refused a connection's bytes (counted in /api/health under `rejected.broker`). */
export type FrameRefusal = "not-connect-first" | "connect-too-large" | "packet-too-large" | "pre-auth-bytes";

export interface FrameLimits {
  /** largest CONNECT (remaining length), bytes: ids, credentials and a last will */
  maxConnectBytes: number;
  /** largest packet after CONNECT (remaining length), bytes */
  maxPacketBytes: number;
  /** most bytes a connection may send before it is authenticated, whatever they are */
  maxPreAuthBytes: number;
}

type Stage = "type" | "length" | "body";

/**
 * Follows the MQTT packet boundaries of one connection's byte stream without keeping a byte of it: only the
 * fixed header is read (MQTT 3.1.1 §2.2: a type byte, then the remaining length in 1-4 bytes of 7 bits), the
 * body is counted and skipped. So a packet that claims more than the limits is refused as soon as its header
 * arrives, before the broker's parser (which waits for whole packets) has buffered any of it. Pure: the
 * caller feeds it what the broker reads and closes the connection on a refusal.
 */
export class MqttFrameMeter {
  private stage: Stage = "type";
  private packets = 0;
  private packetType = 0;
  private length = 0;
  private multiplier = 1;
  private lengthBytes = 0;
  private left = 0;
  private preAuthBytes = 0;
  private authenticated = false;

  constructor(private readonly limits: FrameLimits) {}

  /** From now on only the packet size limit applies (the CONNECT was accepted). */
  markAuthenticated(): void {
    this.authenticated = true;
  }

  /** Account for `chunk`; a refusal means: close the connection, nothing more of it is read. */
  feed(chunk: Uint8Array): FrameRefusal | null {
    const refusal = this.frame(chunk);
    if (refusal || this.authenticated) return refusal;
    this.preAuthBytes += chunk.length;
    return this.preAuthBytes > this.limits.maxPreAuthBytes ? "pre-auth-bytes" : null;
  }

  /** the headers in `chunk`, the bodies skipped; a header past the limits is refused (why it says) */
  private frame(chunk: Uint8Array): FrameRefusal | null {
    let i = 0;
    while (i < chunk.length) {
      if (this.stage === "body") {
        const skip = Math.min(this.left, chunk.length - i);
        this.left -= skip;
        i += skip;
        if (this.left === 0) this.stage = "type";
        continue;
      }
      const byte = chunk[i++] ?? 0;
      if (this.stage === "type") {
        this.packetType = byte >> 4;
        // §3.1: "After a Network Connection is established by a Client to a Server, the first Packet sent
        // from the Client to the Server MUST be a CONNECT Packet."
        if (this.packets === 0 && this.packetType !== 1) return "not-connect-first";
        this.packets++;
        this.stage = "length";
        this.length = 0;
        this.multiplier = 1;
        this.lengthBytes = 0;
        continue;
      }
      this.length += (byte & 0x7f) * this.multiplier;
      this.multiplier *= 128;
      this.lengthBytes++;
      // at most four length bytes (§2.2.3); a fifth continuation is malformed, and too large anyway
      if (byte & 0x80 && this.lengthBytes === 4)
        return this.packetType === 1 ? "connect-too-large" : "packet-too-large";
      if (byte & 0x80) continue;
      const refusal = this.tooLarge();
      if (refusal) return refusal;
      this.left = this.length;
      this.stage = this.left > 0 ? "body" : "type";
    }
    return null;
  }

  private tooLarge(): FrameRefusal | null {
    if (this.packetType === 1) return this.length > this.limits.maxConnectBytes ? "connect-too-large" : null;
    return this.length > this.limits.maxPacketBytes ? "packet-too-large" : null;
  }
}
