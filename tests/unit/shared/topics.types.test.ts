import { describe, expect, it } from "vitest";
import { MqttBus } from "../../../server/mqtt/MqttBus.js";
import { silentLogger } from "../../../shared/logger.js";
import type { Cmd, Move } from "../../../shared/messages.js";
import { topicFilter, topicSchemaOf } from "../../../shared/topicTable.js";
import { topics } from "../../../shared/topics.js";
import { parseWith } from "../../../shared/validation.js";

/**
 * The contract is checked by the compiler: `tsc --noEmit -p tsconfig.json` (npm test's typecheck) fails if any
 * `@ts-expect-error` below stops being an error, that is, if a wrong payload on a typed topic compiles. The
 * function is never called; it exists to be compiled.
 */
function compileOnly(bus: MqttBus): void {
  const start: Cmd = { cmd: "start", id: "a1", user: "alice" };
  const move: Move = { move: "w", ms: 500, seq: 1 };
  // the right payloads compile
  void bus.publish(topics.cmd("ddr"), start);
  bus.send(topics.move("ddr"), move);
  bus.send(topics.roomSonar("ddr2", "ddr", "sonar1"), { origin: "sonar1", value: { distance: 1 }, ts: 0 });
  void bus.announce(topics.presence("ddr", "cleaner"), () => ({ component: "cleaner", online: true, at: 0 }));
  void bus.subscribe(topics.state("ddr"), (state) => state.phase satisfies string);
  void bus.subscribe(topicFilter("log"), (entry) => entry.message satisfies string);

  // @ts-expect-error a command is not a move
  bus.send(topics.move("ddr"), start);
  // @ts-expect-error "x" is no move kind
  bus.send(topics.move("ddr"), { move: "x", ms: 500, seq: 1 });
  // @ts-expect-error a command needs its id and user
  void bus.publish(topics.cmd("ddr"), { cmd: "start" });
  // @ts-expect-error the thermometer's topic takes a temperature, not a time of day
  bus.send(topics.sensor("thermometer"), { origin: "clock", value: "10:00:00", ts: 0 });
  // @ts-expect-error a plain string is no topic of the table: publish it with publishRaw, on purpose
  void bus.publish("ddr/ddr/cmd", start);
  // @ts-expect-error a presence says online as a boolean
  void bus.announce(topics.housePresence("console"), () => ({ component: "console", online: "yes", at: 0 }));
  // @ts-expect-error a subscriber of moves gets moves: a handler of commands does not fit
  void bus.subscribe(topics.move("ddr"), (cmd: Cmd) => cmd.user);
  // @ts-expect-error a plain string is no topic: an unchecked relay uses subscribeUntyped
  void bus.subscribe("ddr/+/state", () => undefined);
}

describe("the typed MQTT contract", () => {
  it("is a compile-time check (this file is typechecked by tsc)", () => {
    expect(typeof compileOnly).toBe("function");
  });

  it("refuses on receipt what it refuses at compile time: the topic's schema drops the wrong payloads", () => {
    const wrong: Array<[string, unknown]> = [
      [topics.move("ddr"), { cmd: "start", id: "a1", user: "alice" }],
      [topics.move("ddr"), { move: "x", ms: 500, seq: 1 }],
      [topics.cmd("ddr"), { cmd: "start" }],
      [topics.sensor("thermometer"), { origin: "clock", value: "10:00:00", ts: 0 }],
      [topics.housePresence("console"), { component: "console", online: "yes", at: 0 }],
    ];
    for (const [topic, payload] of wrong)
      expect(parseWith(topicSchemaOf(topic), payload).ok, topic).toBe(false);
    expect(parseWith(topicSchemaOf(topics.move("ddr")), { move: "w", ms: 500, seq: 1 }).ok).toBe(true);
  });

  it("will not subscribe a typed handler to a filter no one topic holds", async () => {
    const bus = new MqttBus({ url: "mqtt://127.0.0.1:1", clientId: "never-started", logger: silentLogger });
    // casts, as a careless caller would: the table still refuses, before anything reaches the broker
    await expect(bus.subscribe("ddr/sensors/+" as never, () => undefined)).rejects.toThrow(
      '"ddr/sensors/+" is not within one topic of shared/topicTable.ts',
    );
    await expect(bus.subscribe("#" as never, () => undefined)).rejects.toThrow(/"#" is not within one topic/);
  });
});
