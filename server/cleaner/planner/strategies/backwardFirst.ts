import { FACING_DELTA, FACINGS, type Pose } from "../../../../shared/tiles.js";
import { nearest, type GoalScore } from "../nearest.js";
import type { MoveCosts, Path } from "../Path.js";
import type { SearchScratch } from "../SearchScratch.js";
import { TILE_CODE, type TileMap } from "../TileMap.js";

const { free: ZERO, clean: CLEAN } = TILE_CODE;

/**
 * The plan from a robot standing part-way into the tile ahead (a bump stopped it there): `path`, searched
 * as if it stood on its tile, or a plan that begins with a move backward onto the tile behind, whichever
 * `score` ranks lower once the back-up is counted. Any first move but forward or backward needs the robot
 * back on its tile first, one move more; backward is one motion from where it stands (session/driveOn.ts),
 * so it needs none. Equal scores keep `path`.
 */
export function backwardFirst(
  map: TileMap,
  pose: Pose,
  path: Path,
  score: GoalScore,
  costs: MoveCosts,
  scratch: SearchScratch,
): Path {
  const first = path.moves[0];
  if (first === "w" || first === "s" || costs.backward === undefined) return path;
  const { dc, dr } = FACING_DELTA[pose.facing];
  const behind: Pose = { col: pose.col - dc, row: pose.row - dr, facing: pose.facing };
  if (!map.contains(behind)) return path;
  const code = map.cells.charCodeAt(map.index(behind));
  const back =
    code === CLEAN
      ? costs.backward
      : code === ZERO && costs.backwardUnknown !== undefined
        ? costs.backward + costs.backwardUnknown
        : null;
  if (back === null) return path;
  const rest = nearest(map, behind, score, costs, scratch);
  if (!rest) return path;
  const rank = (p: Path, from: Pose, g: number): number => {
    const last = p.poses[p.poses.length - 1] ?? from;
    return score(map.index(last), g, FACINGS.indexOf(last.facing));
  };
  if (!(rank(rest, behind, back + rest.cost) < rank(path, pose, path.cost) + costs.forward)) return path;
  return { moves: ["s", ...rest.moves], poses: [behind, ...rest.poses], cost: back + rest.cost };
}
