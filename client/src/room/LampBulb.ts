import {
  CylinderGeometry,
  Group,
  Mesh,
  MeshLambertMaterial,
  PointLight,
  SphereGeometry,
  type Object3D,
} from "three";
import { ROOM_PALETTE } from "./roomPalette.js";

type LampState = "on" | "off" | "unknown";

const LOOK: Record<LampState, { color: string; emissive: string; intensity: number; light: number }> = {
  on: { color: "#fff3b0", emissive: ROOM_PALETTE.lampOn, intensity: 2.2, light: 6 },
  off: { color: "#8d8d8d", emissive: "#000000", intensity: 0, light: 0 },
  unknown: { color: "#5f6470", emissive: "#000000", intensity: 0, light: 0 },
};

/**
 * The Hue lamp as a bulb on a stand just outside the room's top-right corner. It glows, and lights the
 * floor around it, while RobotState.lamp is "on" (the blinker makes it flash while cleaning).
 */
export class LampBulb {
  readonly object: Object3D;
  private readonly material = new MeshLambertMaterial({});
  private readonly light = new PointLight(ROOM_PALETTE.lampOn, 0, 8, 1.5);
  private state: LampState | null = null;

  constructor(cols: number) {
    const group = new Group();
    group.name = "lamp";
    group.position.set(cols + 0.7, 0, -0.7);
    const pole = new Mesh(
      new CylinderGeometry(0.04, 0.06, 1.2, 12),
      new MeshLambertMaterial({ color: "#444" }),
    );
    pole.position.y = 0.6;
    group.add(pole);
    const bulb = new Mesh(new SphereGeometry(0.26, 24, 16), this.material);
    bulb.position.y = 1.35;
    bulb.name = "bulb";
    group.add(bulb);
    this.light.position.y = 1.35;
    group.add(this.light);
    this.object = group;
    this.set("unknown");
  }

  set(state: LampState): void {
    if (state === this.state) return;
    this.state = state;
    const look = LOOK[state];
    this.material.color.set(look.color);
    this.material.emissive.set(look.emissive);
    this.material.emissiveIntensity = look.intensity;
    this.light.intensity = look.light;
  }
}
