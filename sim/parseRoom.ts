import { parseScene, SceneError, type Scene } from "../shared/scene.js";
import { BlockedTiles } from "./BlockedTiles.js";

/**
 * A scene a robot can clean: valid as a scene (parseScene: the field and why) and with its end-point
 * reachable from the robot's start over the tiles no permanent furniture touches (the sim's own geometry,
 * BlockedTiles). The server checks every room write with it and the browser's room editor checks every edit
 * with it, so both say the same words. Pure: no I/O, no DOM.
 */
export function parseRoom(data: unknown, label = "scene"): Scene {
  const scene = parseScene(data, label);
  const { col, row } = scene.end;
  if (!BlockedTiles.permanentIn(scene).reachableFrom(scene.robot).has(`${col},${row}`))
    throw new SceneError(`${label}: end: the end-point (${col},${row}) cannot be reached from the start`);
  return scene;
}
