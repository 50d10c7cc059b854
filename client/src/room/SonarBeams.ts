import { BoxGeometry, Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, type Object3D } from "three";
import type { SonarSpec } from "../../../shared/scene.js";
import { facingVector } from "./coords.js";
import { ROOM_PALETTE } from "./roomPalette.js";

const BEAM_HEIGHT = 0.25;
const BEAM_WIDTH = 0.18;

interface Beam {
  material: MeshBasicMaterial;
}

/**
 * The two sonars on the walls and their beams across the room. A beam lights up while the sonar sees the
 * robot (its snapshot distance is not null), the way sonar1 confirms the start-point and sonar2 the end.
 */
export class SonarBeams {
  readonly object: Object3D;
  private readonly beams = new Map<string, Beam>();

  constructor(sonars: readonly SonarSpec[], cols: number, rows: number) {
    const group = new Group();
    group.name = "sonars";
    const bodyMaterial = new MeshLambertMaterial({ color: ROOM_PALETTE.sonarBody });
    for (const s of sonars) {
      const { dx, dy } = facingVector(s.facing);
      const body = new Mesh(new BoxGeometry(0.3, 0.3, 0.3), bodyMaterial);
      body.position.set(s.x, BEAM_HEIGHT, s.y);
      body.name = s.name;
      group.add(body);

      // The beam runs from the sonar to the opposite wall.
      const length = dx > 0 ? cols - s.x : dx < 0 ? s.x : dy > 0 ? rows - s.y : s.y;
      const material = new MeshBasicMaterial({
        color: ROOM_PALETTE.beamEmpty,
        transparent: true,
        opacity: 0.12,
      });
      const along = Math.max(length, 0.01);
      const beam = new Mesh(
        new BoxGeometry(dx !== 0 ? along : BEAM_WIDTH, 0.03, dy !== 0 ? along : BEAM_WIDTH),
        material,
      );
      beam.position.set(s.x + (dx * length) / 2, BEAM_HEIGHT, s.y + (dy * length) / 2);
      beam.name = `${s.name}-beam`;
      group.add(beam);
      this.beams.set(s.name, { material });
    }
    this.object = group;
  }

  /** `sonars` from a snapshot: distance in tiles, null when the beam is empty */
  update(sonars: ReadonlyArray<{ name: string; distance: number | null }>): void {
    for (const reading of sonars) {
      const beam = this.beams.get(reading.name);
      if (!beam) continue;
      const lit = reading.distance !== null;
      beam.material.opacity = lit ? 0.75 : 0.12;
      beam.material.color.set(lit ? ROOM_PALETTE.beamSeeing : ROOM_PALETTE.beamEmpty);
    }
  }
}
