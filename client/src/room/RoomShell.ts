import {
  BoxGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  RingGeometry,
  type Object3D,
} from "three";
import type { Scene } from "../../../shared/scene.js";
import { ROOM_PALETTE } from "./roomPalette.js";

const WALL_HEIGHT = 0.5;
const WALL_THICKNESS = 0.15;

/**
 * What never changes in a room: the four walls around the floor and the marks of the start-point (watched
 * by sonar1) and the end-point (watched by sonar2).
 */
export function buildRoomShell(scene: Scene): Object3D {
  const { cols, rows } = scene.room;
  const group = new Group();
  group.name = "room-shell";
  const wallMaterial = new MeshLambertMaterial({ color: ROOM_PALETTE.wall });
  const t = WALL_THICKNESS;
  const walls: Array<[number, number, number, number]> = [
    // [centre x, centre z, length along x, length along z]
    [cols / 2, -t / 2, cols + 2 * t, t],
    [cols / 2, rows + t / 2, cols + 2 * t, t],
    [-t / 2, rows / 2, t, rows],
    [cols + t / 2, rows / 2, t, rows],
  ];
  for (const [x, z, w, d] of walls) {
    const wall = new Mesh(new BoxGeometry(w, WALL_HEIGHT, d), wallMaterial);
    wall.position.set(x, WALL_HEIGHT / 2, z);
    wall.name = "wall";
    group.add(wall);
  }
  group.add(marker(scene.start, ROOM_PALETTE.startPoint, "start-point"));
  group.add(marker(scene.end, ROOM_PALETTE.endPoint, "end-point"));
  return group;
}

function marker(cell: { col: number; row: number }, color: string, name: string): Object3D {
  const ring = new Mesh(new RingGeometry(0.3, 0.42, 32), new MeshBasicMaterial({ color }));
  ring.rotation.x = -Math.PI / 2;
  ring.position.set(cell.col + 0.5, 0.004, cell.row + 0.5);
  ring.name = name;
  return ring;
}
