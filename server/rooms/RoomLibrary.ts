import { promises as fs } from "node:fs";
import path from "node:path";
import type { Logger } from "../../shared/logger.js";
import { SceneError, type Scene } from "../../shared/scene.js";
import { beamDistance } from "../../shared/sonarBeam.js";
import { convertLegacyScene } from "../../sim/legacy/convertLegacyScene.js";
import { parseLegacyScene } from "../../sim/legacy/LegacySceneSchema.js";
import { JsLiteralError, parseJsObjectLiteral } from "../../sim/legacy/parseJsObjectLiteral.js";
import { parseRoom } from "../../sim/parseRoom.js";
import { loadSceneFile } from "../../sim/sceneLoader.js";
import { writeFileAtomic } from "../atomicWrite.js";

/** One room of the library, as GET /api/rooms lists it. */
export interface RoomEntry {
  id: string;
  name: string;
  cols: number;
  rows: number;
  builtIn: boolean;
}

/** What a write was refused for: `status` is the HTTP answer (400 bad scene, 404, 409). */
export class RoomError extends Error {
  constructor(
    readonly status: 400 | 404 | 409,
    message: string,
  ) {
    super(message);
    this.name = "RoomError";
  }
}

/** The file name of the robots' rooms in DATA_DIR: `{"ddr":"furnished-10x10"}`. */
const ROBOT_ROOMS = "robot-rooms.json";

/**
 * The rooms a robot can run: the built-in scenes (sim/scenes/*.json, read-only) and the rooms admins saved
 * (DATA_DIR/rooms/{id}.json, one file a room, written atomically). A room is a scene; its id is the scene's
 * `name`. Every write is validated as a scene (parseScene) and as a room a robot can clean (`checkRoom`)
 * before anything is written. Also keeps which room each robot runs (DATA_DIR/robot-rooms.json), so a
 * restart keeps it.
 */
export class RoomLibrary {
  private readonly rooms = new Map<string, { scene: Scene; builtIn: boolean }>();
  private robotRooms: Record<string, string> = {};

  constructor(
    private readonly builtInDir: string,
    private readonly dataDir: string,
    private readonly logger: Logger,
  ) {}

  private get userDir(): string {
    return path.join(this.dataDir, "rooms");
  }

  /** Read every room; a file that is not a valid room is skipped with one warning naming it. */
  async load(): Promise<void> {
    this.rooms.clear();
    for (const [dir, builtIn] of [
      [this.builtInDir, true],
      [this.userDir, false],
    ] as const) {
      for (const file of await jsonFiles(dir)) {
        try {
          const scene = await loadSceneFile(path.join(dir, file));
          if (this.rooms.has(scene.name)) throw new SceneError(`${file}: room ${scene.name} is there twice`);
          this.rooms.set(scene.name, { scene, builtIn });
        } catch (err) {
          if (!(err instanceof SceneError)) throw err;
          this.logger.warn({ file: path.join(dir, file) }, `room file skipped: ${err.message}`);
        }
      }
    }
    try {
      const text = await fs.readFile(path.join(this.dataDir, ROBOT_ROOMS), "utf8");
      const parsed = JSON.parse(text) as unknown;
      if (typeof parsed === "object" && parsed !== null)
        this.robotRooms = Object.fromEntries(
          Object.entries(parsed).filter((e): e is [string, string] => typeof e[1] === "string"),
        );
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code !== "ENOENT")
        this.logger.warn({ err: (err as Error).message }, `${ROBOT_ROOMS} skipped`);
    }
  }

  list(): RoomEntry[] {
    return [...this.rooms.values()]
      .map(({ scene, builtIn }) => ({
        id: scene.name,
        name: scene.name,
        cols: scene.room.cols,
        rows: scene.room.rows,
        builtIn,
      }))
      .sort((a, b) => a.id.localeCompare(b.id));
  }

  get(id: string): Scene | null {
    return this.rooms.get(id)?.scene ?? null;
  }

  /** The room robot `robot` runs, when one was chosen and is still in the library. */
  roomOf(robot: string): Scene | null {
    const id = this.robotRooms[robot];
    return id === undefined ? null : this.get(id);
  }

  /** A new room (POST /api/rooms): 409 when the id is taken. */
  async create(body: unknown): Promise<Scene> {
    const scene = checkRoom(body);
    if (this.rooms.has(scene.name)) throw new RoomError(409, `name: a room ${scene.name} exists already`);
    await this.write(scene);
    return scene;
  }

  /** A 2018 sceneConfig.js, converted on the server, saved as a new room. */
  async importLegacy(text: string, name: string, startDistance: number): Promise<Scene> {
    let data: unknown;
    try {
      data = parseJsObjectLiteral(text);
    } catch (err) {
      if (err instanceof JsLiteralError) throw new RoomError(400, `legacy: ${err.message}`);
      throw err;
    }
    let converted;
    try {
      converted = convertLegacyScene(parseLegacyScene(data, "legacy"), { name });
    } catch (err) {
      if (err instanceof SceneError) throw new RoomError(400, err.message);
      throw err;
    }
    const scene = checkRoom(converted.scene);
    const sonar1 = scene.sonars.find((s) => s.name === "sonar1");
    const seen = sonar1 ? beamDistance(sonar1, scene.robot.col + 0.5, scene.robot.row + 0.5) : null;
    if (seen === null || seen > startDistance)
      throw new RoomError(
        400,
        `startDistance: sonar1 sees the start ${seen === null ? "not at all" : `${seen} tiles away`}, so START would be refused at ${startDistance}`,
      );
    for (const w of converted.warnings) this.logger.info({ room: name }, `legacy import: ${w}`);
    return this.create(scene);
  }

  /** PUT /api/rooms/{id}: the same id, or a rename to a free one (the old file goes). */
  async update(id: string, body: unknown, inUse: (id: string) => boolean): Promise<Scene> {
    const old = this.rooms.get(id);
    if (!old) throw new RoomError(404, `no room ${id}`);
    if (old.builtIn) throw new RoomError(409, `${id} is a built-in room: save it as a new room`);
    const scene = checkRoom(body);
    if (scene.name !== id) {
      if (this.rooms.has(scene.name)) throw new RoomError(409, `name: a room ${scene.name} exists already`);
      if (inUse(id)) throw new RoomError(409, `${id} is in use by a robot: switch the robot first`);
    }
    await this.write(scene);
    if (scene.name !== id) await this.remove(id);
    return scene;
  }

  /** DELETE /api/rooms/{id}: not a built-in, not a room a robot runs. */
  async delete(id: string, inUse: (id: string) => boolean): Promise<void> {
    const room = this.rooms.get(id);
    if (!room) throw new RoomError(404, `no room ${id}`);
    if (room.builtIn) throw new RoomError(409, `${id} is a built-in room and cannot be deleted`);
    if (inUse(id)) throw new RoomError(409, `${id} is in use by a robot: switch the robot first`);
    await this.remove(id);
  }

  /** Remember robot `robot`'s room (PUT /api/robots/{id}/room), for the next boot. */
  async setRoomOf(robot: string, id: string): Promise<void> {
    this.robotRooms = { ...this.robotRooms, [robot]: id };
    await writeFileAtomic(path.join(this.dataDir, ROBOT_ROOMS), `${JSON.stringify(this.robotRooms)}\n`);
  }

  private async write(scene: Scene): Promise<void> {
    await writeFileAtomic(
      path.join(this.userDir, `${scene.name}.json`),
      `${JSON.stringify(scene, null, 2)}\n`,
    );
    this.rooms.set(scene.name, { scene, builtIn: false });
  }

  private async remove(id: string): Promise<void> {
    await fs.rm(path.join(this.userDir, `${id}.json`), { force: true });
    this.rooms.delete(id);
  }
}

/** A scene a robot can clean (sim/parseRoom.ts, the editor's own check), else a 400 naming the field. */
export function checkRoom(body: unknown): Scene {
  try {
    return parseRoom(body, "scene");
  } catch (err) {
    if (err instanceof SceneError) throw new RoomError(400, err.message);
    throw err;
  }
}

async function jsonFiles(dir: string): Promise<string[]> {
  try {
    return (await fs.readdir(dir)).filter((f) => f.endsWith(".json") && !f.startsWith(".")).sort();
  } catch (err) {
    if ((err as NodeJS.ErrnoException).code === "ENOENT") return [];
    throw err;
  }
}
