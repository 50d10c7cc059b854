import { describe, expect, it } from "vitest";
import type { RunFile } from "../../../../shared/runFile.js";
import { describeDivergence } from "../../../../client/src/views/replay/describeDivergence.js";
import { ReplayTimeline } from "../../../../client/src/views/replay/ReplayTimeline.js";
import { replayRun } from "../../../../sim/RunReplayer.js";
import { recordedRun } from "./recordedRun.js";

/** The world's pose at each world input of a replay, on the recording's own sim times (a second opinion). */
function posesBySimTime(file: RunFile): Array<{ t: number; x: number; y: number }> {
  const out: Array<{ t: number; x: number; y: number }> = [];
  replayRun(file, (entry, world) => {
    if (entry.type === "advance" || entry.type === "command") {
      const p = world.pose();
      out.push({ t: world.time(), x: p.x, y: p.y });
    }
  });
  return out;
}

describe("ReplayTimeline", () => {
  it("re-simulates a run, checks it against the recording and puts START at play time 0", () => {
    const file = recordedRun();
    const tl = new ReplayTimeline(file);
    expect(tl.divergence).toBeNull();
    expect(tl.duration).toBe(file.result.endT - file.result.startT);
    const start = tl.snapshotAt(0);
    expect(start?.robot.x).toBeCloseTo(0.5, 6);
    expect(start?.robot.y).toBeCloseTo(0.5, 6);
  });

  it("seeking to any instant gives the pose the world had at that sim time", () => {
    const file = recordedRun();
    const tl = new ReplayTimeline(file);
    const startT = file.result.startT;
    const poses = posesBySimTime(file).filter((p) => p.t >= startT);
    expect(poses.length).toBeGreaterThan(20);
    for (const p of poses) {
      const s = tl.snapshotAt(p.t - startT);
      expect(s?.robot.x, `x at ${p.t}`).toBeCloseTo(p.x, 6);
      expect(s?.robot.y, `y at ${p.t}`).toBeCloseTo(p.y, 6);
    }
    // in between two check points the pose is between theirs
    const [a, b] = [poses[5], poses[6]] as [(typeof poses)[0], (typeof poses)[0]];
    const mid = tl.snapshotAt((a.t + b.t) / 2 - startT);
    expect(mid?.robot.y).toBeGreaterThanOrEqual(Math.min(a.y, b.y) - 1e-9);
    expect(mid?.robot.y).toBeLessThanOrEqual(Math.max(a.y, b.y) + 1e-9);
    // the end is where the recording says the robot ended
    const end = tl.snapshotAt(tl.duration);
    expect(end?.robot.x).toBeCloseTo(file.result.finalPose.x, 6);
    expect(end?.robot.y).toBeCloseTo(file.result.finalPose.y, 6);
  });

  it("shows what the cleaner believed and the moves and bumps so far at each instant", () => {
    const tl = new ReplayTimeline(recordedRun());
    expect(tl.beliefAt(0)?.map[0]).toBe("100000");
    // the first move is sent at START itself
    expect(tl.figuresAt(0)).toEqual({ moves: 1, bumps: 0 });
    expect(tl.figuresAt(-1)).toEqual({ moves: 0, bumps: 0 });
    const bump = tl.nextMark(0, ["bump"]);
    expect(bump?.text).toBe("bump into box");
    if (!bump) return;
    expect(tl.figuresAt(bump.at - 1).bumps).toBe(0);
    expect(tl.figuresAt(bump.at).bumps).toBe(1);
    expect(tl.figuresAt(tl.duration)).toEqual({ moves: 3, bumps: 1 });
    const end = tl.beliefAt(tl.duration);
    expect(end?.phase).toBe("stopped");
    expect(end?.map.slice(0, 4)).toEqual(["100000", "100000", "000000", "x00000"]);
  });

  it("jumps from mark to mark: START, bump, obstacle, re-check, stop, end, in time order", () => {
    const tl = new ReplayTimeline(recordedRun());
    // the bump comes before the cleaner's belief that follows it; obstacle and re-check are one belief,
    // stop and end one instant
    expect(tl.marks.map((m) => m.kind)).toEqual(["start", "bump", "obstacle", "recheck", "stop", "end"]);
    const jumps: string[] = [];
    let t = -1;
    for (let m = tl.nextMark(t); m; m = tl.nextMark(t)) {
      jumps.push(m.kind);
      expect(m.at).toBeGreaterThan(t);
      t = m.at;
    }
    // a jump goes to the next instant that has a mark, never to the one shown
    expect(jumps).toEqual(["start", "bump", "obstacle", "stop"]);
    expect(tl.nextMark(0, ["obstacle"])?.text).toBe("obstacle learnt at column 0, row 3");
    expect(tl.nextMark(0, ["recheck"])?.text).toBe("re-checked column 1, row 2: free");
    expect(tl.previousMark(tl.duration, ["bump"])?.kind).toBe("bump");
    expect(tl.previousMark(tl.nextMark(0)?.at ?? 0)?.kind).toBe("start");
    expect(tl.previousMark(0)).toBeNull();
    expect(tl.nextMark(tl.duration)).toBeNull();
    // the log shows the marks up to the instant shown
    expect(tl.marksUntil(0)).toBe(1);
    expect(tl.marksUntil(tl.duration)).toBe(tl.marks.length);
  });

  it("a carry-back starts the sim time over; the play time goes on", () => {
    const file = recordedRun({ carryBack: true });
    const tl = new ReplayTimeline(file);
    expect(tl.divergence).toBeNull();
    const carry = tl.nextMark(0, ["carryBack"]);
    expect(carry).not.toBeNull();
    if (!carry) return;
    // just after it the robot is back on its start tile, later than anything before it
    const after = tl.snapshotAt(carry.at + 1);
    expect(after?.robot.x).toBeCloseTo(0.5, 6);
    expect(after?.robot.y).toBeCloseTo(0.5, 6);
    expect(tl.duration).toBeGreaterThan(carry.at + 1000);
    const end = tl.snapshotAt(tl.duration);
    expect(end?.robot.y).toBeCloseTo(file.result.finalPose.y, 6);
    expect(tl.figuresAt(tl.duration).moves).toBe(4);
  });

  it("a recording edited by one command diverges, and says where in words", () => {
    const file = recordedRun();
    const i = file.timeline.findIndex((e) => e.type === "command" && e.cmd.kind === "forward");
    const edited = structuredClone(file);
    const entry = edited.timeline[i];
    if (entry?.type !== "command" || entry.cmd.kind !== "forward") throw new Error("no forward command");
    entry.cmd.ms = 500;
    const tl = new ReplayTimeline(edited);
    expect(tl.divergence).not.toBeNull();
    expect(tl.divergenceAt).not.toBeNull();
    const words = describeDivergence(tl.divergence ?? { simTimeMs: 0, expected: null, got: null });
    const d = tl.divergence;
    const commandT = file.timeline[i]?.t ?? 0;
    expect(d?.simTimeMs).toBeGreaterThanOrEqual(commandT);
    expect(d?.simTimeMs).toBeLessThanOrEqual(commandT + 1000);
    expect(words).toMatch(
      /^The replay differs from the recording at sim time \d+\.\d\d s: the recording has a \w+ \(.*at \d+\.\d\d s\), the re-simulation gave a \w+ \(.*at \d+\.\d\d s\)\./,
    );
  });

  it("a physical robot's run is laid out from its reported poses and bumps, never re-simulated", () => {
    const run = recordedRun();
    const file: RunFile = {
      ...run,
      kind: "playback",
      world: null,
      timeline: [
        { type: "start", t: 1000, user: "bob" },
        { type: "pose", t: 1000, x: 0.5, y: 0.5, heading: 180 },
        { type: "pose", t: 3000, x: 0.5, y: 2.5, heading: 180 },
        { type: "bump", t: 3500, object: "wall" },
        { type: "pose", t: 4000, x: 1.5, y: 2.5, heading: 90 },
      ],
      result: { ...run.result, startT: 1000, endT: 4000, bumps: 1 },
    };
    const tl = new ReplayTimeline(file);
    expect(tl.kind).toBe("playback");
    expect(tl.divergence).toBeNull();
    expect(tl.duration).toBe(3000);
    expect(tl.snapshotAt(1000)?.robot).toMatchObject({ x: 0.5, y: 1.5 });
    expect(tl.snapshotAt(2500)?.robot.heading).toBeCloseTo(135, 6);
    expect(tl.figuresAt(3000).bumps).toBe(1);
  });
});
