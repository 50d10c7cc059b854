import { BoxGeometry, Group, Mesh, MeshLambertMaterial, type Object3D } from "three";
import type { StaticObstacle } from "../../../shared/scene.js";
import { ROOM_PALETTE } from "./roomPalette.js";

const HEIGHT = 0.7;

/**
 * The scene's furniture as boxes. An obstacle with `activeMs` exists only part of the time, so each box is
 * shown only while the latest snapshot lists it in `activeStatics`; before any snapshot, only the permanent
 * ones are shown.
 */
export class StaticObstacles {
  readonly object: Object3D;
  private readonly boxes = new Map<string, Mesh>();

  constructor(obstacles: readonly StaticObstacle[]) {
    const group = new Group();
    group.name = "static-obstacles";
    const material = new MeshLambertMaterial({ color: ROOM_PALETTE.furniture });
    for (const o of obstacles) {
      const box = new Mesh(new BoxGeometry(o.w, HEIGHT, o.h), material);
      box.position.set(o.x + o.w / 2, HEIGHT / 2, o.y + o.h / 2);
      box.name = o.name;
      box.visible = o.activeMs === undefined;
      this.boxes.set(o.name, box);
      group.add(box);
    }
    this.object = group;
  }

  setActive(names: readonly string[]): void {
    const active = new Set(names);
    for (const [name, box] of this.boxes) box.visible = active.has(name);
  }
}
