/**
 * Motion constants shared by the simulator and the cleaner. The 2018 protocol commands moves by duration,
 * so the cleaner must know how long one tile takes: TILE_MS at ROBOT_SPEED tiles per second is one tile.
 */
export const ROBOT_SPEED = 2; // tiles per second
export const TILE_MS = 1000 / ROBOT_SPEED;
export const TURN_MS = 300;
