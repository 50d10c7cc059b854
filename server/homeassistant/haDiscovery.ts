import type { HaState } from "../../shared/messages.js";
import type { RobotState } from "../../shared/state.js";
import { topics } from "../../shared/topics.js";

/** The entities one robot shows in Home Assistant, by discovery object id. */
export const HA_ENTITIES = ["vacuum", "progress", "temperature", "last_run", "lamp"] as const;
export type HaEntity = (typeof HA_ENTITIES)[number];

const COMPONENT: Record<HaEntity, "vacuum" | "sensor" | "binary_sensor"> = {
  vacuum: "vacuum",
  progress: "sensor",
  temperature: "sensor",
  last_run: "sensor",
  lamp: "binary_sensor",
};

/** HA's vacuum states (VacuumActivity) that ours map to */
export type HaVacuumState = HaState["state"];

/** The node id of a robot's entities (discovery topic `<prefix>/<component>/<node>/<object>/config`). */
export const nodeIdOf = (robot: string) => `ddr_${robot}`;
/** The robot of a node id, or null when the node is not one of ours. */
export const robotOfNode = (node: string) => (node.startsWith("ddr_") ? node.slice(4) : null);

export function discoveryTopic(prefix: string, robot: string, entity: HaEntity): string {
  return `${prefix}/${COMPONENT[entity]}/${nodeIdOf(robot)}/${entity}/config`;
}

/**
 * Our phases as HA's vacuum states: a run stopped by the user, the temperature or the clock leaves the
 * robot idle where it is; one stopped by an obstacle, a silent sensor or a lost robot is an error; a run
 * done ends at the end-point, which is the robot's dock.
 */
export function haVacuumState(state: Pick<RobotState, "phase" | "reason">): HaVacuumState {
  switch (state.phase) {
    case "cleaning":
      return "cleaning";
    case "returning":
      return "returning";
    case "done":
      return "docked";
    case "idle":
      return "idle";
    case "stopped":
      return state.reason === "obstacle" || state.reason === "sensor-timeout" || state.reason === "robot-lost"
        ? "error"
        : "idle";
  }
}

/** The last finished run as a word, when `state` is one. */
export function lastRunOf(state: Pick<RobotState, "phase" | "reason">): string | null {
  if (state.phase === "done") return "done";
  if (state.phase === "stopped") return `stopped: ${state.reason ?? "user"}`;
  return null;
}

/**
 * The discovery config of one entity of one robot (HA's MQTT discovery; keys as HA documents them for the
 * MQTT vacuum with the state schema, sensor and binary_sensor). Availability is the robot's cleaner
 * presence, which carries `{"online": true|false}`. The device block groups a robot's five entities.
 */
export function discoveryConfig(robot: string, entity: HaEntity, version: string): Record<string, unknown> {
  const node = nodeIdOf(robot);
  const common = {
    unique_id: `${node}_${entity}`,
    object_id: `${node}_${entity}`,
    state_topic: topics.haState(robot),
    availability: [
      {
        topic: topics.presence(robot, "cleaner"),
        value_template: "{{ 'online' if value_json.online else 'offline' }}",
      },
    ],
    device: {
      identifiers: [node],
      name: `DDR Cleaner ${robot}`,
      manufacturer: "DDR Cleaner",
      model: "floor-cleaning robot",
      sw_version: version,
    },
  };
  switch (entity) {
    case "vacuum":
      return {
        ...common,
        name: null, // the device's name: the entity is the device's main feature
        command_topic: topics.haCmd(robot),
        payload_start: '{"cmd":"start"}',
        payload_stop: '{"cmd":"stop"}',
        supported_features: ["start", "stop"],
      };
    case "progress":
      return {
        ...common,
        name: "Progress",
        value_template: "{{ value_json.progress }}",
        unit_of_measurement: "%",
        state_class: "measurement",
        icon: "mdi:progress-check",
      };
    case "temperature":
      return {
        ...common,
        name: "Temperature",
        value_template: "{{ value_json.temperature }}",
        unit_of_measurement: "°C",
        device_class: "temperature",
        state_class: "measurement",
      };
    case "last_run":
      return {
        ...common,
        name: "Last run",
        value_template: "{{ value_json.last_run }}",
        icon: "mdi:history",
      };
    case "lamp":
      return {
        ...common,
        name: "Lamp",
        value_template: "{{ value_json.lamp }}",
        payload_on: "ON",
        payload_off: "OFF",
        device_class: "light",
      };
  }
}
