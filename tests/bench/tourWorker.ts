import { loadSceneFile } from "../../sim/sceneLoader.js";
import { tourTimings } from "./tourTimings.js";

/**
 * A child process of `npm run bench`: times the known-map planner alone on the scene file it is given
 * (argv[2]) and sends the timings back. A process of its own, so the plan and repair figures are those of
 * the planner, not of the bench's heap: after the scenes and the generated rooms the bench process holds
 * their results, and a garbage collection of that heap landing in a repair was most of its p99.
 */
const file = process.argv[2];
if (file === undefined) throw new Error("tourWorker: the scene file is missing (argv[2])");
process.send?.(tourTimings(await loadSceneFile(file)));
process.disconnect?.();
