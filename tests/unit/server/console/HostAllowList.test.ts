import { describe, expect, it } from "vitest";
import { HostAllowList } from "../../../../server/console/HostAllowList.js";

const machine = {
  hostname: "cleaner-box",
  interfaces: {
    lo: [{ address: "127.0.0.1" }, { address: "::1" }],
    eth0: [{ address: "192.168.1.20" }, { address: "fe80::1" }],
  },
} as unknown as Parameters<typeof HostAllowList.forBind>[1];

describe("HostAllowList", () => {
  it("on all interfaces: the loopback names, the hostname and every interface's address", () => {
    const list = HostAllowList.forBind("0.0.0.0", machine);
    for (const host of [
      "localhost:3000",
      "127.0.0.1",
      "[::1]:3000",
      "cleaner-box",
      "cleaner-box.local:3000",
      "192.168.1.20:3000",
      "[fe80::1]",
      "LOCALHOST",
      "localhost.",
    ])
      expect(list.allows(host), host).toBe(true);
    for (const host of [
      "evil.example",
      "evil.example:3000",
      "127.0.0.1.evil.example",
      "192.168.1.21",
      "",
      "localhost:3000:1",
      "[::1",
      undefined,
    ])
      expect(list.allows(host), String(host)).toBe(false);
  });

  it("on one address: that address and the local names, not the other interfaces", () => {
    const list = HostAllowList.forBind("192.168.1.20", machine);
    expect(list.allows("192.168.1.20:3000")).toBe(true);
    expect(list.allows("localhost")).toBe(true);
    expect(list.allows("[fe80::1]")).toBe(false);
  });
});
