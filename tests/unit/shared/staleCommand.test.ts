import { describe, expect, it } from "vitest";
import {
  COMMAND_CLOCK_TOLERANCE_MS,
  COMMAND_MAX_AGE_MS,
  COMMAND_REPLY_MS,
  staleCommand,
} from "../../../shared/staleCommand.js";

const NOW = Date.UTC(2026, 0, 15, 9, 0, 0);

describe("staleCommand", () => {
  it("keeps the answer's way back and the clocks' disagreement inside the console's wait", () => {
    expect(COMMAND_MAX_AGE_MS + COMMAND_CLOCK_TOLERANCE_MS).toBe(COMMAND_REPLY_MS);
  });

  it.each([
    ["no stamp (an older client)", undefined, null],
    ["just sent", NOW, null],
    ["as old as may be", NOW - COMMAND_MAX_AGE_MS, null],
    ["stamped a little ahead (the console's clock is fast)", NOW + COMMAND_CLOCK_TOLERANCE_MS, null],
  ])("carries out a command %s", (_what, ts, expected) => {
    expect(staleCommand(ts, NOW)).toBe(expected);
  });

  it.each([
    [
      "a millisecond too old",
      NOW - COMMAND_MAX_AGE_MS - 1,
      "command is 4.1 s old; commands older than 4 s are refused (the console stops waiting for an answer after 5 s)",
    ],
    [
      "42 s old",
      NOW - 42_000,
      "command is 42 s old; commands older than 4 s are refused (the console stops waiting for an answer after 5 s)",
    ],
    [
      "stamped 3.5 s ahead",
      NOW + 3500,
      "command is dated 3.5 s ahead of the cleaner's clock; the console's and the cleaner's clocks must agree within 1 s (synchronise them, NTP)",
    ],
  ])("refuses a command %s, saying why", (_what, ts, reason) => {
    expect(staleCommand(ts, NOW)).toBe(reason);
  });
});
