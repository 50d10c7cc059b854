import { TOPIC_TABLE } from "../../shared/topicTable.js";

/**
 * The second levels of `ddr/…` that are the house's, not a robot's (`ddr/sensors/…`, `ddr/ctrl/…`,
 * `ddr/devices/…`, `ddr/presence/…`): read off the contract, so a new house-wide topic needs no edit here.
 */
const HOUSE_LEVELS: ReadonlySet<string> = new Set(
  Object.values(TOPIC_TABLE).flatMap(({ pattern }) => {
    const [root, second] = pattern.split("/");
    return root === "ddr" && second !== undefined && second !== "{robot}" ? [second] : [];
  }),
);

/**
 * The robot id a topic or filter names in the robot level of `ddr/{robot}/…` when it is not one of `known`
 * (ROBOTS), else null: null too for the house's topics, other roots (Home Assistant's discovery) and a
 * wildcard in that level (`ddr/+/state`; what an account may read is its filters' affair). With credentials
 * a client could otherwise make up robots: each made-up id's retained state, presence and scene would stay
 * in the broker's store and the console's lists for good.
 */
export function unknownRobot(topic: string, known: ReadonlySet<string>): string | null {
  const [root, second] = topic.split("/", 2);
  if (root !== "ddr" || second === undefined || second === "+" || second === "#") return null;
  return HOUSE_LEVELS.has(second) || known.has(second) ? null : second;
}
