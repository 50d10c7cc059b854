import { FACING_DELTA, FACINGS, type Pose } from "../../../../shared/tiles.js";
import type { ObstacleLedger } from "../ObstacleLedger.js";

/** Two hits closer in time than this tell no speed worth trusting (the sim's physics step is 10 ms). */
const MIN_SPAN_MS = 200;
/** An edge this far behind the robot's front (tiles) is still taken as at it: the bump's timing is 10 ms. */
const EDGE_SLACK = 0.05;

/**
 * When the tile ahead of the robot is clear of a moving object that rolls away along the robot's heading,
 * or null when no such object is known. Each bump of a translation tells where the object's near edge was
 * at that instant (the robot's front, `elapsedMs` into the tile); two bumps of one moving object from this
 * heading, on the robot's line, give its speed along it (`pose.facing` is the heading of the move: for a
 * backward move, the way the robot backs, whose bumps the ledger records with that heading). The robot, faster, would catch up and bump again
 * at every tile (a move each); waiting where it stands until the edge has passed the tile ahead costs only
 * time. Conservative on purpose: the whole tile must be clear at the start of the move, not at its end, so
 * a robot part-way into its move (a bump leaves it there) does not reach the edge either. A prediction is
 * trusted no further ahead than `horizonMs` after the last bump: a ball rolling to and fro turns.
 */
export function recedingMoverClearsAt(
  ledger: ObstacleLedger,
  cols: number,
  pose: Pose,
  now: number,
  tileMs: number,
  horizonMs: number,
): number | null {
  const { dc, dr } = FACING_DELTA[pose.facing];
  const facing = FACINGS.indexOf(pose.facing);
  const alongRow = dr === 0;
  const line = alongRow ? pose.row : pose.col;
  const sign = alongRow ? dc : dr;
  // the along-heading coordinate of the near boundary of the tile at col/row `k` of the robot's line
  const near = (k: number) => (sign > 0 ? k : -(k + 1));
  const ahead = near(alongRow ? pose.col + dc : pose.row + dr);
  let best: number | null = null;
  ledger.objects.forEach((obj, o) => {
    if (!obj.moving) return;
    // the two latest bumps of this object from this heading on the robot's line: (time, edge)
    let t2 = -Infinity;
    let e2 = 0;
    let t1 = -Infinity;
    let e1 = 0;
    for (const i of ledger.tilesOf(o)) {
      const hit = ledger.lastHit(i);
      if (hit.facing !== facing || !Number.isFinite(hit.elapsedMs) || ledger.inferred(i)) continue;
      const col = i % cols;
      const row = (i - col) / cols;
      if ((alongRow ? row : col) !== line) continue;
      const at = ledger.lastBumpAt(i);
      const edge = near(alongRow ? col : row) + hit.elapsedMs / tileMs;
      if (at > t2) {
        t1 = t2;
        e1 = e2;
        t2 = at;
        e2 = edge;
      } else if (at > t1) {
        t1 = at;
        e1 = edge;
      }
    }
    if (t1 === -Infinity || t2 - t1 < MIN_SPAN_MS || e2 <= e1) return;
    const speed = (e2 - e1) / (t2 - t1);
    // only an edge now in the tile ahead holds the robot up (one behind its front went elsewhere: turned)
    const edge = e2 + speed * (now - t2);
    if (edge < ahead - EDGE_SLACK || edge >= ahead + 1) return;
    const clear = t2 + (ahead + 1 - e2) / speed;
    if (clear - t2 > horizonMs) return;
    best = best === null ? clear : Math.max(best, clear);
  });
  return best;
}
