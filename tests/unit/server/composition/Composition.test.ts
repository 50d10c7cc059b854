import { describe, expect, it } from "vitest";
import type { Component } from "../../../../server/composition/Component.js";
import { Composition } from "../../../../server/composition/Composition.js";
import { silentLogger } from "../../../../shared/logger.js";

/** A component that writes what happens to it into `journal`; `failStart`/`failStop` make that step throw. */
class Recorded implements Component {
  constructor(
    readonly name: string,
    private readonly journal: string[],
    private readonly fail: { start?: boolean; stop?: boolean } = {},
  ) {}

  start(): Promise<void> {
    this.journal.push(`start ${this.name}`);
    return this.fail.start ? Promise.reject(new Error(`${this.name} cannot start`)) : Promise.resolve();
  }

  stop(): Promise<void> {
    this.journal.push(`stop ${this.name}`);
    return this.fail.stop ? Promise.reject(new Error(`${this.name} cannot stop`)) : Promise.resolve();
  }
}

class Other extends Recorded {}

describe("Composition", () => {
  it("starts in order, stops in reverse, and goes on past a stop that fails", async () => {
    const journal: string[] = [];
    const c = new Composition(silentLogger);
    for (const name of ["a", "b", "c"]) await c.add(new Recorded(name, journal, { stop: name === "b" }));
    await c.stop();
    expect(journal).toEqual(["start a", "start b", "start c", "stop c", "stop b", "stop a"]);
    expect(c.names()).toEqual([]);
  });

  it("replaces a component in its place, and removes one by name", async () => {
    const journal: string[] = [];
    const c = new Composition(silentLogger);
    for (const name of ["a", "b", "c"]) await c.add(new Recorded(name, journal));
    const next = new Recorded("b", journal);
    await c.replace(next);
    expect(c.get("b", Recorded)).toBe(next);
    await c.remove("a");
    expect(c.names()).toEqual(["b", "c"]);
    await c.stop();
    expect(journal.slice(3)).toEqual(["stop b", "start b", "stop a", "stop c", "stop b"]);
  });

  it("stops a component whose start failed, keeps it out, and throws its error", async () => {
    const journal: string[] = [];
    const c = new Composition(silentLogger);
    await c.add(new Recorded("a", journal));
    await expect(c.add(new Recorded("b", journal, { start: true }))).rejects.toThrow("b cannot start");
    expect(journal).toEqual(["start a", "start b", "stop b"]);
    expect(c.names()).toEqual(["a"]);
  });

  it("refuses a second component of a name, and names what runs when one is missing", async () => {
    const c = new Composition(silentLogger);
    await c.add(new Recorded("a", []));
    await expect(c.add(new Recorded("a", []))).rejects.toThrow("a component a is already running");
    await expect(c.replace(new Recorded("z", []))).rejects.toThrow("no component z is running (running: a)");
    await expect(c.remove("z")).rejects.toThrow("no component z is running (running: a)");
    expect(c.get("a", Other)).toBeUndefined(); // there is an a, but not of that class
  });
});
