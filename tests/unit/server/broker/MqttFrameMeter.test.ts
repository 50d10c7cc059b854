import { describe, expect, it } from "vitest";
import { MqttFrameMeter } from "../../../../server/broker/MqttFrameMeter.js";

const limits = { maxConnectBytes: 100, maxPacketBytes: 50, maxPreAuthBytes: 300 };
const bytes = (...b: number[]) => Uint8Array.from(b);

/** The fixed-header meter alone: packet boundaries followed across chunks, limits applied by packet type. */
describe("MqttFrameMeter", () => {
  it.each([
    ["a CONNECT within the limit", [bytes(0x10, 100, ...new Array<number>(100).fill(0))], null],
    ["a CONNECT one byte over", [bytes(0x10, 101)], "connect-too-large"],
    [
      "a CONNECT claiming 256 MiB - 1 (four length bytes)",
      [bytes(0x10, 0xff, 0xff, 0xff, 0x7f)],
      "connect-too-large",
    ],
    ["a fifth length byte", [bytes(0x10, 0x80, 0x80, 0x80, 0x80, 0x01)], "connect-too-large"],
    ["a PUBLISH first", [bytes(0x30, 0)], "not-connect-first"],
    ["a length split across chunks", [bytes(0x10), bytes(0xe5), bytes(0x00)], "connect-too-large"],
    [
      "more than the pre-auth budget in small packets",
      [bytes(0x10, 0), bytes(...new Array<number>(151).fill(0).flatMap(() => [0xc0, 0]))],
      "pre-auth-bytes",
    ],
  ] as const)("%s", (_name, chunks, expected) => {
    const m = new MqttFrameMeter(limits);
    let got: string | null = null;
    for (const c of chunks) got ??= m.feed(c);
    expect(got).toBe(expected);
  });

  it("applies the packet limit, not the CONNECT one, to later packets; a body spans chunks", () => {
    const m = new MqttFrameMeter(limits);
    expect(m.feed(bytes(0x10, 3, 1))).toBeNull(); // CONNECT body: 1 of 3 bytes
    expect(m.feed(bytes(2, 3, 0x30, 50))).toBeNull(); // the CONNECT's rest, then a PUBLISH of 50
    m.markAuthenticated();
    expect(m.feed(new Uint8Array(50))).toBeNull(); // its body
    expect(m.feed(bytes(0x30, 51))).toBe("packet-too-large");
  });

  it("stops counting the pre-auth budget once authenticated", () => {
    const m = new MqttFrameMeter(limits);
    expect(m.feed(bytes(0x10, 0))).toBeNull();
    m.markAuthenticated();
    for (let i = 0; i < 1000; i++) expect(m.feed(bytes(0xc0, 0))).toBeNull(); // PINGREQs
  });
});
