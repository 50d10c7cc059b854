import { describe, expect, it } from "vitest";
import { VirtualClock } from "../../../../shared/clock.js";
import { LoginLimiter } from "../../../../server/console/LoginLimiter.js";

describe("LoginLimiter", () => {
  it("refuses after five failures per username, whatever the IP, until the window passes", () => {
    const clock = new VirtualClock();
    const limiter = new LoginLimiter({ clock, maxFailures: 5, windowMs: 60_000 });
    for (let i = 0; i < 5; i++) {
      expect(limiter.retryAfterMs(`10.0.0.${i}`, "admin")).toBe(0);
      limiter.fail(`10.0.0.${i}`, "admin");
      clock.advance(1000);
    }
    expect(limiter.retryAfterMs("10.0.0.99", "admin")).toBe(60_000 - 5000);
    expect(limiter.retryAfterMs("10.0.0.99", "bob")).toBe(0);
    clock.advance(55_000);
    expect(limiter.retryAfterMs("10.0.0.99", "admin")).toBe(0);
  });

  it("refuses an IP that guesses many usernames", () => {
    const limiter = new LoginLimiter({ clock: new VirtualClock(), maxFailures: 3 });
    for (const name of ["a", "b", "c"]) limiter.fail("1.2.3.4", name);
    expect(limiter.retryAfterMs("1.2.3.4", "d")).toBeGreaterThan(0);
    expect(limiter.retryAfterMs("5.6.7.8", "d")).toBe(0);
  });

  it("forgets a username's failures after a success", () => {
    const limiter = new LoginLimiter({ clock: new VirtualClock(), maxFailures: 2 });
    limiter.fail("1.1.1.1", "alice");
    limiter.succeed("2.2.2.2", "alice");
    limiter.fail("3.3.3.3", "alice");
    expect(limiter.retryAfterMs("4.4.4.4", "alice")).toBe(0);
  });
});
