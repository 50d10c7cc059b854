import { test } from "vitest";
import { runScripted, roomOf } from "/work/main/tests/unit/server/cleaner/session/scriptedRobot.js";
const EMPTY = Array(8).fill("........");
const FIXED = [".....S..", ".....S..", "..TT.S..", "..TT....", "........", "......P.", "........", "........"];
const names = { S: "shelf", T: "table", P: "plant" };
test("measure", () => {
  for (const strategy of ["seed", "default"] as const)
    for (const [label, world] of [["empty", EMPTY], ["fixed", FIXED]] as const)
      for (const maxRechecks of [1, 3]) {
        const r = runScripted({ room: roomOf(8, 8), world, names, settings: { strategy, maxRechecks } });
        const counts = r.moves.reduce<Record<string, number>>((a, m) => ((a[m.move] = (a[m.move] ?? 0) + 1), a), {});
        console.log(strategy, label, "maxRechecks", maxRechecks, r.session.phase, r.session.message, JSON.stringify(counts), "\n" + r.session.map.toRows().join("\n"));
      }
});
