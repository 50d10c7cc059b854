import { test } from "vitest";
import { runScripted, roomOf } from "/work/main/tests/unit/server/cleaner/session/scriptedRobot.js";
import { defaultStrategy } from "/work/main/server/cleaner/planner/strategies/default.js";
import { seedStrategy } from "/work/main/server/cleaner/planner/strategies/seed.js";
import { FACING_DELTA, turnLeft, turnRight, type Pose } from "/work/main/shared/tiles.js";
const W: Record<string, string[]> = {
 empty: Array(8).fill("........"),
 fixed: [".....S..", ".....S..", "..TT.S..", "..TT....", "........", "......P.", "........", "........"],
 lshape: ["......xxxx","......xxxx","......xxxx","..xx..xxxx","..........","..........","..........",".........."],
 furnished: ["...xxx....","..........",".........x",".........x", "....xx...x","....xx....", ".x.....x..","..........","..........",".........."],
};
const names = { S: "shelf", T: "table", P: "plant" };
test("trace", () => {
  const world = W[process.env.W ?? "fixed"]!;
  const strategy = process.env.STRAT === "seed" ? seedStrategy : defaultStrategy({ maxRechecks: Number(process.env.MR ?? 1) });
  const r = runScripted({ room: roomOf(world[0]!.length, world.length), world, names, bumpElapsedMs: Number(process.env.EL ?? 0), strategy });
  let p: Pose = { col: 0, row: 0, facing: "s" };
  let line = ""; let n = 0;
  for (const e of r.effects) {
    if (e.type === "move") {
      n++;
      const m = e.move.move;
      if (m === "a") p = { ...p, facing: turnLeft(p.facing) };
      if (m === "d") p = { ...p, facing: turnRight(p.facing) };
      if (m === "w") { const d = FACING_DELTA[p.facing]; p = { ...p, col: p.col + d.dc, row: p.row + d.dr }; }
      line += m === "w" ? `(${p.col},${p.row})` : m === "s" ? "" : m;
    }
    if (e.type === "log" && e.message.startsWith("bumped")) { const d = FACING_DELTA[p.facing]; p = { ...p, col: p.col - d.dc, row: p.row - d.dr }; line += `!${n}${e.message.slice(e.message.indexOf(" at ")+4)} `; }
    if (e.type === "log" && e.message.startsWith("cleaning finished")) line += ` [END ${n}] `;
  }
  console.log(n, line);
});
