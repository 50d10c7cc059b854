import { Group, Mesh, MeshLambertMaterial, SphereGeometry, type Object3D } from "three";
import { ROOM_PALETTE } from "./roomPalette.js";

export interface MovingBox {
  name: string;
  /** top-left corner in tile units, like a scene path point */
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Balls and cats: one rounded body per moving obstacle of the latest (interpolated) snapshot. */
export class MovingObstacles {
  readonly object: Object3D;
  private readonly bodies = new Map<string, Mesh>();
  private readonly geometry = new SphereGeometry(0.5, 24, 16);
  private readonly material = new MeshLambertMaterial({ color: ROOM_PALETTE.moving });

  constructor() {
    this.object = new Group();
    this.object.name = "moving-obstacles";
  }

  update(boxes: readonly MovingBox[]): void {
    const seen = new Set<string>();
    for (const b of boxes) {
      seen.add(b.name);
      let body = this.bodies.get(b.name);
      if (!body) {
        body = new Mesh(this.geometry, this.material);
        body.name = b.name;
        this.bodies.set(b.name, body);
        this.object.add(body);
      }
      const height = Math.min(b.w, b.h);
      body.scale.set(b.w, height, b.h);
      body.position.set(b.x + b.w / 2, height / 2, b.y + b.h / 2);
    }
    for (const [name, body] of this.bodies) {
      if (seen.has(name)) continue;
      this.object.remove(body);
      this.bodies.delete(name);
    }
  }
}
