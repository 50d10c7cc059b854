import { FACING_DELTA, FACINGS, turnLeft, turnRight, type Facing } from "../shared/tiles.js";
import type {
  CommandKind,
  Interruption,
  SimEvent,
  TranslationKind,
  TurnKind,
  WorldCommand,
} from "./simTypes.js";

/** Positions are kept in integer micro-tiles, so a move and the same move backward cancel exactly. */
const MICRO = 1_000_000;

interface Translation {
  kind: TranslationKind;
  id: number | undefined;
  /** < 0: until a collision or a halt */
  ms: number;
  startAt: number;
  sign: 1 | -1;
  /**
   * The current leg: its start pose, direction, and the elapsed time it began at. A move has one leg, unless
   * a 2018 client turned the robot on the way: each turn's end starts a new leg in the new facing.
   */
  fromX: number;
  fromY: number;
  dx: number;
  dy: number;
  legOffset: number;
  /** elapsed time of the pose the robot is at: where a halt or a collision leaves it */
  okElapsed: number;
}

interface Turn {
  kind: TurnKind;
  id: number | undefined;
  ms: number;
  startAt: number;
  to: Facing;
}

/** Tells whether moving the centre from (x0, y0) to (x1, y1) at time t hits something, and what. */
export type HitTest = (x0: number, y0: number, x1: number, y1: number, t: number) => string | null;

/**
 * The robot's body and its running motion: a translation or a 90° turn, or both at once for a 2018 client's
 * `concurrent` commands (2018 let the robot turn while it moved: here it goes on in its old facing until the
 * turn ends, then in the new one, for the rest of the move's time). A translation's pose is computed from
 * its leg's start and elapsed time, never accumulated, so a TILE_MS move at ROBOT_SPEED ends exactly one
 * tile further; a turn ends on an exact heading.
 */
export class RobotKinematics {
  private px: number;
  private py: number;
  private translation: Translation | null = null;
  private turn: Turn | null = null;

  constructor(
    col: number,
    row: number,
    private facingNow: Facing,
    private readonly speed: number,
  ) {
    this.px = (col + 0.5) * MICRO;
    this.py = (row + 0.5) * MICRO;
  }

  get x(): number {
    return this.px / MICRO;
  }

  get y(): number {
    return this.py / MICRO;
  }

  /** During a turn, the facing it started from; it changes when the turn ends. */
  get facing(): Facing {
    return this.facingNow;
  }

  isMoving(): boolean {
    return this.translation !== null || this.turn !== null;
  }

  /** Put the robot at rest at (x, y) tiles facing `facing` (a recording's starting state, a carry-back). */
  place(x: number, y: number, facing: Facing): void {
    this.translation = null;
    this.turn = null;
    this.px = Math.round(x * MICRO);
    this.py = Math.round(y * MICRO);
    this.facingNow = facing;
  }

  /** When the next running motion ends by itself, or null (nothing running, or a move until collision). */
  endsAt(): number | null {
    let end: number | null = null;
    for (const m of [this.translation, this.turn])
      if (m && m.ms >= 0 && (end === null || m.startAt + m.ms < end)) end = m.startAt + m.ms;
    return end;
  }

  /** Degrees clockwise from north at sim time `now`, interpolated linearly during a turn. */
  heading(now: number): number {
    const base = FACINGS.indexOf(this.facingNow) * 90;
    const turn = this.turn;
    if (!turn) return base;
    const f = turn.ms > 0 ? Math.min(1, Math.max(0, (now - turn.startAt) / turn.ms)) : 1;
    const h = base + (turn.kind === "turnRight" ? 90 : -90) * f;
    return ((h % 360) + 360) % 360;
  }

  /** Start, replace, refuse or halt a motion at time t; returns the events that this ends or refuses. */
  apply(cmd: WorldCommand, t: number): SimEvent[] {
    const tr = this.translation;
    if (cmd.kind === "halt") {
      const halted = done(t, "halt", cmd.id, 0);
      const out: SimEvent[] = [];
      if (tr) {
        this.translation = null;
        out.push(done(t, tr.kind, tr.id, tr.okElapsed, "halt"));
      }
      const turn = this.turn;
      if (turn) {
        // Unlike 2018 (rotations could not be stopped), a halt stops a turn at once, so STOP takes effect
        // within milliseconds whatever the robot is doing. The robot then settles on the nearer right
        // angle, as a robot with a heading controller does: its start facing if less than half turned.
        const elapsedMs = Math.max(0, Math.min(turn.ms, t - turn.startAt));
        this.turn = null;
        if (elapsedMs * 2 >= turn.ms) this.facingNow = turn.to;
        out.push(done(t, turn.kind, turn.id, elapsedMs, "halt"));
      }
      return [...out, halted];
    }
    if (!Number.isFinite(cmd.ms)) throw new RangeError(`${cmd.kind}: ms must be a finite number`);
    const ignored = (reason: string): SimEvent[] => [
      { type: "ignored", at: t, ...idOf(cmd.id), kind: cmd.kind, reason },
    ];
    const isTurn = cmd.kind === "turnLeft" || cmd.kind === "turnRight";
    // 2018 too ignored a turn during a turn; a concurrent move may start during one
    if (this.turn && (isTurn || cmd.concurrent !== true))
      return ignored(`a turn (${this.turn.kind}) is running`);
    if (cmd.kind === "turnLeft" || cmd.kind === "turnRight") {
      if (tr && cmd.concurrent !== true)
        return ignored(`the robot is moving (${tr.kind}); a turn needs it at rest`);
      if (cmd.ms < 0) throw new RangeError(`${cmd.kind}: ms must be >= 0`);
      const to = cmd.kind === "turnLeft" ? turnLeft(this.facingNow) : turnRight(this.facingNow);
      this.turn = { kind: cmd.kind, id: cmd.id, ms: cmd.ms, startAt: t, to };
      return [];
    }
    const translation: Translation = {
      kind: cmd.kind,
      id: cmd.id,
      ms: cmd.ms,
      startAt: t,
      sign: cmd.kind === "forward" ? 1 : -1,
      fromX: 0,
      fromY: 0,
      dx: 0,
      dy: 0,
      legOffset: 0,
      okElapsed: 0,
    };
    this.newLeg(translation);
    this.translation = translation;
    return tr ? [done(t, tr.kind, tr.id, tr.okElapsed, "replaced")] : [];
  }

  /**
   * Bring the motion to sim time t. A translation that would make the robot overlap something stops at its
   * last pose that did not (the previous check point) and reports the collision; finished motions report
   * moveDone. Returns those terminal events.
   */
  advance(t: number, hitTest: HitTest): SimEvent[] {
    const out: SimEvent[] = [];
    const tr = this.translation;
    if (tr) {
      const atEnd = tr.ms >= 0 && t >= tr.startAt + tr.ms;
      const elapsed = atEnd ? tr.ms : Math.round((t - tr.startAt) * 1000) / 1000;
      const travel = Math.round(this.speed * (elapsed - tr.legOffset) * 1000); // tiles/s × ms → micro-tiles
      const nx = tr.fromX + tr.dx * travel;
      const ny = tr.fromY + tr.dy * travel;
      const hit = hitTest(this.x, this.y, nx / MICRO, ny / MICRO, t);
      if (hit !== null) {
        this.translation = null;
        out.push({
          type: "collision",
          at: t,
          objectName: hit,
          ...idOf(tr.id),
          kind: tr.kind,
          elapsedMs: tr.okElapsed,
        });
      } else {
        this.px = nx;
        this.py = ny;
        tr.okElapsed = elapsed;
        if (atEnd) {
          this.translation = null;
          out.push(done(t, tr.kind, tr.id, elapsed));
        }
      }
    }
    const turn = this.turn;
    if (turn && t >= turn.startAt + turn.ms) {
      this.turn = null;
      this.facingNow = turn.to;
      if (this.translation) this.newLeg(this.translation); // a 2018 turn on the way: on in the new facing
      out.push(done(t, turn.kind, turn.id, turn.ms));
    }
    return out;
  }

  /** Start the translation's next leg here, in the robot's facing now. */
  private newLeg(tr: Translation): void {
    const { dc, dr } = FACING_DELTA[this.facingNow];
    tr.fromX = this.px;
    tr.fromY = this.py;
    tr.dx = dc * tr.sign;
    tr.dy = dr * tr.sign;
    tr.legOffset = tr.okElapsed;
  }
}

function done(
  at: number,
  kind: CommandKind,
  id: number | undefined,
  elapsedMs: number,
  interrupted?: Interruption,
): SimEvent {
  return { type: "moveDone", at, ...idOf(id), kind, elapsedMs, ...(interrupted ? { interrupted } : {}) };
}

/** `{ id }` only when there is one, so events never carry `id: undefined`. */
function idOf(id: number | undefined): { id?: number } {
  return id === undefined ? {} : { id };
}
