/**
 * The colours of everything drawn in the 3D room, in one table, so the meshes and the room's legend
 * (RoomLegend) can never disagree. Floor tiles are coloured by tileColors.ts, which the map legend shows.
 */
export const ROOM_PALETTE = {
  robotBody: "#e23b3b",
  robotHeading: "#ffd23f",
  trail: "#ffffff",
  plan: "#2f6df6",
  sonarBody: "#1f3b73",
  beamEmpty: "#ff4d4d",
  beamSeeing: "#5cff7a",
  startPoint: "#3d7bf2",
  endPoint: "#a855f7",
  furniture: "#8a5a34",
  moving: "#e0457b",
  wall: "#d9dde3",
  lampOn: "#ffd84a",
} as const;

/** How a legend entry's swatch is drawn: a filled square, a round body, a line, a dashed line or a ring. */
export type SwatchShape = "box" | "round" | "line" | "dashed" | "ring" | "beam";

export interface RoomLegendEntry {
  color: string;
  shape: SwatchShape;
  label: string;
}

/** What a newcomer sees in the room, in words, in the order the eye meets it. */
export const ROOM_LEGEND: readonly RoomLegendEntry[] = [
  { color: ROOM_PALETTE.robotBody, shape: "round", label: "robot, yellow tip = heading" },
  { color: ROOM_PALETTE.trail, shape: "line", label: "path driven" },
  { color: ROOM_PALETTE.plan, shape: "dashed", label: "planned path, dot = goal" },
  { color: ROOM_PALETTE.beamEmpty, shape: "beam", label: "sonar beam: empty" },
  { color: ROOM_PALETTE.beamSeeing, shape: "beam", label: "sonar beam: sees robot" },
  { color: ROOM_PALETTE.startPoint, shape: "ring", label: "start-point" },
  { color: ROOM_PALETTE.endPoint, shape: "ring", label: "end-point" },
  { color: ROOM_PALETTE.furniture, shape: "box", label: "furniture" },
  { color: ROOM_PALETTE.moving, shape: "round", label: "ball or cat (moving)" },
  { color: ROOM_PALETTE.lampOn, shape: "round", label: "Hue lamp, lit" },
];
