import { describe, expect, it } from "vitest";
import { VirtualClock } from "../../../shared/clock.js";

describe("VirtualClock", () => {
  it("fires timeouts and intervals in time order, same-instant ones in scheduling order", () => {
    const clock = new VirtualClock(100);
    const seen: string[] = [];
    clock.timeout(50, () => seen.push(`a@${clock.now()}`));
    clock.interval(20, () => seen.push(`i@${clock.now()}`));
    clock.timeout(40, () => seen.push(`b@${clock.now()}`));
    clock.advance(60);
    expect(seen).toEqual(["i@120", "b@140", "i@140", "a@150", "i@160"]);
    expect(clock.now()).toBe(160);
  });

  it("does not fire cancelled timers, and time moves only when told", () => {
    const clock = new VirtualClock();
    let fired = 0;
    const t = clock.timeout(10, () => fired++);
    const i = clock.interval(5, () => fired++);
    t.cancel();
    i.cancel();
    clock.advance(100);
    expect(fired).toBe(0);
    expect(clock.pending()).toBe(0);
    expect(clock.nextAt()).toBeNull();
  });

  it("lets go of cancelled timers as time advances, without anyone asking nextAt()", () => {
    const clock = new VirtualClock();
    let fired = 0;
    const tick = clock.interval(1000, () => fired++);
    // a move timeout set and cancelled at every move, time moved on by advance() alone
    for (let i = 0; i < 10_000; i++) {
      clock.timeout(5000, () => fired++).cancel();
      clock.advance(1);
    }
    expect(fired).toBe(10);
    // the queue itself (private): cancelled timers are dropped, the live interval stays
    expect((clock as unknown as { queue: unknown[] }).queue).toHaveLength(1);
    tick.cancel();
  });

  it("step() jumps to the next timer only", () => {
    const clock = new VirtualClock();
    const seen: number[] = [];
    clock.timeout(30, () => seen.push(clock.now()));
    clock.timeout(10, () => seen.push(clock.now()));
    expect(clock.nextAt()).toBe(10);
    expect(clock.step()).toBe(true);
    expect(seen).toEqual([10]);
    expect(clock.step()).toBe(true);
    expect(seen).toEqual([10, 30]);
    expect(clock.step()).toBe(false);
  });

  it("runs timers scheduled by timers when they fall due in the same advance", () => {
    const clock = new VirtualClock();
    const seen: number[] = [];
    clock.timeout(10, () => clock.timeout(5, () => seen.push(clock.now())));
    clock.advance(20);
    expect(seen).toEqual([15]);
  });
});
