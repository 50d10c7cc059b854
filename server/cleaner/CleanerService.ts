import type { Clock, Timer } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import type { Cmd, CmdReply, Ctrl, HueLampStatus, RoomCmd, LogEntry } from "../../shared/messages.js";
import type { RuntimeSettings } from "../../shared/settings.js";
import type { RobotState } from "../../shared/state.js";
import { parseScene, roomInfo, SceneError, type RoomInfo } from "../../shared/scene.js";
import { staleCommand } from "../../shared/staleCommand.js";
import { topics } from "../../shared/topics.js";
import { addressedTo } from "../fleet/addressedTo.js";
import type { MqttBus } from "../mqtt/MqttBus.js";
import type { MapStore } from "./MapStore.js";
import type { RunJournal } from "./RunJournal.js";
import { withRuntimeSettings } from "./cleanerSettingsFrom.js";
import {
  createSession,
  isRunning,
  step,
  toRobotState,
  type CleanerSettings,
  type Effect,
  type Session,
  type SessionEvent,
} from "./session/index.js";

export interface CleanerServiceOptions {
  robotId: string;
  room: RoomInfo;
  /** the settings at boot (cleanerSettingsFrom): runtime settings replace them between runs */
  settings: CleanerSettings;
  bus: MqttBus;
  clock: Clock;
  /**
   * The wall clock commands are stamped with by the console (`Cmd.ts`, ms since the epoch), against which a
   * command's age is judged; default `clock` (tests whose commands carry no stamp)
   */
  wallClock?: Clock;
  logger: Logger;
  maps: MapStore;
  /** where a run in progress is noted, so a restart after a crash mid-run halts the robot (none: no note) */
  journal?: RunJournal;
  /** the lamp the blinker drives: its ctrlEvents are mirrored in the state (default hueLamp) */
  lamp?: "hueLamp" | "robotLed";
  /**
   * The deployment's default robot (ROBOT_ID; unset: this one, as outside a fleet). It keeps the 2018
   * house-wide sonar and ctrl topics; every other robot has its own (shared/topics.ts `roomSonar`).
   */
  defaultRobot?: string;
  /** how long a carry-back or room switch waits for the sim's answer, ms of clock time; default 5000 */
  simReplyTimeoutMs?: number;
  /**
   * Told, after each session step, the event, its effects and how long the step took in real ms (the
   * planner runs inside steps): for benchmarks. The session itself is never timed when this is unset.
   */
  onStep?: (step: { event: SessionEvent; effects: readonly Effect[]; ms: number }) => void;
  /**
   * Told every state as it is published, in order: an observer in this process (npm run simulate) reads
   * them here instead of subscribing to the retained topic, which would add a delivery and a parse per state.
   */
  onState?: (state: RobotState) => void;
}

/**
 * The cleaner's imperative shell: it turns MQTT messages and clock ticks into session events, runs the pure
 * `step`, and carries out the effects it returns (moves, replies, blinker, map saves, logs), then publishes
 * the state retained. Events are handled one at a time in arrival order, also across the async map load.
 */
export class CleanerService {
  private session: Session;
  private queue: Promise<void> = Promise.resolve();
  /** > 0 while a step's effects are being carried out (its state is not published before they are done) */
  private settling = 0;
  /** the one timer the session asked for (a `timer` effect), and when it is due */
  private timer: { at: number; handle: Timer } | null = null;
  private stopped = false;
  private lastPublished = "";
  private queued = 0;
  private lampStatus: { reachable: boolean; error: string | null } | null = null;
  /** settings an admin published during a run: they apply once it has ended */
  private pendingSettings: RuntimeSettings | null = null;
  private settings: CleanerSettings;
  /** the room the robot runs: the options' at first, then the one the last switch loaded */
  private room: RoomInfo;
  /** the carry-backs and room switches waiting for the sim's answer, by id */
  private readonly simReplies = new Map<string, (reply: CmdReply) => void>();

  constructor(private readonly opts: CleanerServiceOptions) {
    this.settings = opts.settings;
    this.room = opts.room;
    this.session = createSession(opts.room, this.settings);
  }

  get state(): RobotState {
    const state = toRobotState(this.session, this.opts.robotId, this.opts.clock.now());
    return { ...state, lampStatus: this.lampStatus };
  }

  async start(): Promise<void> {
    const { bus, robotId } = this.opts;
    const now = () => this.opts.clock.now();
    await this.recoverInterruptedRun();
    await bus.subscribe(topics.cmd(robotId), (cmd) =>
      this.enqueueTask(async () => {
        // judged when its turn comes: a room switch ahead of it may have held the queue for seconds
        const stale = this.staleness(cmd);
        if (stale) return this.refuseStale(cmd.cmd.toUpperCase(), cmd, stale);
        const savedMap = cmd.cmd === "start" && this.settings.useMap ? await this.loadMap() : null;
        await this.dispatch({ type: "cmd", cmd, now: now(), savedMap });
      }),
    );
    await bus.subscribe(topics.roomCmd(robotId), (cmd) => this.enqueueTask(() => this.placeRobot(cmd)));
    await bus.subscribe(topics.simCtrlReply(robotId), (reply) => {
      this.simReplies.get(reply.id)?.(reply);
    });
    await bus.subscribe(topics.event(robotId), (event) =>
      this.enqueue(() => ({ type: "robot", event, now: now() })),
    );
    for (const sonar of ["sonar1", "sonar2"] as const)
      await bus.subscribe(topics.roomSonar(robotId, this.defaultRobot, sonar), (reading) => {
        if (this.isMine(reading.robot)) this.enqueue(() => ({ type: "sensor", reading, now: now() }));
      });
    await bus.subscribe(topics.sensor("thermometer"), (reading) =>
      this.enqueue(() => ({ type: "sensor", reading, now: now() })),
    );
    await bus.subscribe(topics.sensor("clock"), (reading) =>
      this.enqueue(() => ({ type: "sensor", reading, now: now() })),
    );
    const lamp = topics.robotCtrl(robotId, this.defaultRobot, this.opts.lamp ?? "hueLamp");
    await bus.subscribe(lamp, (msg: Ctrl) => {
      if (this.isMine(msg.robot)) this.enqueue(() => ({ type: "lamp", payload: msg.payload, now: now() }));
    });
    await bus.subscribe(topics.settings(robotId), (settings) => {
      this.queued++;
      this.queue = this.queue
        .then(() => {
          this.pendingSettings = settings;
          this.applyPendingSettings();
        })
        .finally(() => this.queued--);
    });
    // The lamp's health never affects cleaning (R-BlinkHue is best effort); it is shown and logged.
    await bus.subscribe(topics.hueLampStatus(), (status) => this.onLampStatus(status));
    this.publishState();
  }

  async stop(): Promise<void> {
    this.stopped = true;
    this.arm(null);
    await this.queue;
  }

  /** when the timer the session asked for is due (clock ms), or null: it holds none */
  get timerAt(): number | null {
    return this.timer?.at ?? null;
  }

  /** events waiting in the queue or being handled (the map load at START is asynchronous) */
  get pending(): number {
    return this.queued;
  }

  private enqueue(make: () => SessionEvent | Promise<SessionEvent>): void {
    this.enqueueTask(async () => this.dispatch(await make()));
  }

  /** Run `task` in the event queue: after every event before it, before every event after it. */
  private enqueueTask(task: () => Promise<void>): void {
    this.queued++;
    this.queue = this.queue
      .then(task)
      .catch((err: unknown) => this.opts.logger.error({ err: (err as Error).stack }, "cleaner event failed"))
      .finally(() => this.queued--);
  }

  /**
   * A command that came too late (shared/staleCommand.ts): the console has told its sender that nothing
   * happened, so nothing does. Answered, in case the console still listens, and logged; the session never
   * sees it.
   */
  private async refuseStale(what: string, cmd: Cmd | RoomCmd, reason: string): Promise<void> {
    await this.run({
      type: "log",
      level: "warn",
      message: `${what} from ${cmd.user} refused: ${reason}`,
      data: { id: cmd.id, user: cmd.user, ts: cmd.ts },
    });
    await this.run({ type: "reply", reply: { id: cmd.id, ok: false, reason } });
  }

  /** Why a command must not be carried out now, it came so late (shared/staleCommand.ts), or null. */
  private staleness(cmd: Cmd | RoomCmd): string | null {
    return staleCommand(cmd.ts, (this.opts.wallClock ?? this.opts.clock).now());
  }

  /**
   * A carry-back or a room switch (console → here → sim). Only while no run is going on, checked here, in
   * the event queue, so no START can slip in between the check and the sim's answer (the queue waits for
   * it). The session then knows the robot is on the start pose (`placed`), the state goes out, and only
   * then the answer, so the console's reply carries the new state.
   */
  private async placeRobot(cmd: RoomCmd): Promise<void> {
    const reply = (ok: boolean, reason?: string) =>
      this.run({ type: "reply", reply: { id: cmd.id, ok, ...(reason ? { reason } : {}) } });
    const stale = this.staleness(cmd);
    if (stale) return this.refuseStale(cmd.action === "load" ? "room switch" : "carry-back", cmd, stale);
    if (isRunning(this.session)) return reply(false, "the robot is cleaning: press STOP first");
    let room = this.room;
    if (cmd.action === "load") {
      try {
        room = roomInfo(parseScene(cmd.scene, "room"));
      } catch (err) {
        if (err instanceof SceneError) return reply(false, err.message);
        throw err;
      }
    }
    const answer = await this.askSim(cmd);
    if (!answer.ok) return reply(false, answer.reason ?? "the simulated room refused");
    this.room = room;
    const savedMap = this.settings.useMap ? await this.loadMap() : null;
    await this.dispatch({ type: "placed", room, user: cmd.user, now: this.opts.clock.now(), savedMap });
    return reply(true);
  }

  /** Forward a RoomCmd to the sim and wait for its answer (or say it gave none in time). */
  private askSim(cmd: RoomCmd): Promise<CmdReply> {
    const { bus, robotId, clock } = this.opts;
    return new Promise((resolve) => {
      const timer = clock.timeout(this.opts.simReplyTimeoutMs ?? 5000, () => {
        this.simReplies.delete(cmd.id);
        resolve({ id: cmd.id, ok: false, reason: "the simulated room did not answer" });
      });
      this.simReplies.set(cmd.id, (answer) => {
        timer.cancel();
        this.simReplies.delete(cmd.id);
        resolve(answer);
      });
      bus.send(topics.simCtrl(robotId), cmd);
    });
  }

  private async dispatch(event: SessionEvent): Promise<void> {
    const { onStep } = this.opts;
    const began = onStep ? performance.now() : 0;
    const before = this.session;
    const { session, effects } = step(before, event);
    if (onStep) onStep({ event, effects, ms: performance.now() - began });
    this.session = session;
    const { journal } = this.opts;
    // noted before the first move goes out, cleared once the last effect (the map save) is done
    if (journal && !isRunning(before) && isRunning(session))
      await journal.begin({
        robot: this.opts.robotId,
        room: this.room.name,
        user: session.user,
        startedAt: session.startedAt ?? this.opts.clock.now(),
      });
    // the state says what the effects did only once they are done: a lamp status arriving during the map
    // save would otherwise publish "done" before the map is on disk
    this.settling++;
    try {
      for (const effect of effects) await this.run(effect);
      if (journal && isRunning(before) && !isRunning(session)) await journal.end();
    } finally {
      this.settling--;
    }
    this.applyPendingSettings();
    this.publishState();
  }

  /**
   * A journal left by the previous process means it died mid-run (kill -9, a crash, a power cut): the
   * robot may still be carrying out its last move and the blinker may have left the lamp on. Halt the robot,
   * switch the blinker off, and say so; the session starts idle with that message, so the console records
   * the run as interrupted (its history closes a run whose robot comes back idle).
   */
  private async recoverInterruptedRun(): Promise<void> {
    const found = await this.opts.journal?.recover();
    if (!found) return;
    const seq = this.session.nextSeq;
    await this.run({ type: "move", move: { move: "h", ms: 0, seq } });
    await this.run({ type: "blinker", payload: "off" });
    const who = "entry" in found && found.entry.user ? ` started by ${found.entry.user}` : "";
    const message = `the run${who} was interrupted: the cleaner restarted mid-run; the robot was halted`;
    this.session = { ...this.session, nextSeq: seq + 1, message };
    await this.run({
      type: "log",
      level: "warn",
      message,
      data: "entry" in found ? { ...found.entry } : { journal: found.corrupt },
    });
  }

  /** Runtime settings (PUT /api/settings) take effect between runs, never in the middle of one. */
  private applyPendingSettings(): void {
    const next = this.pendingSettings;
    if (!next || isRunning(this.session)) return;
    this.pendingSettings = null;
    const settings = withRuntimeSettings(this.session.settings, next);
    // createSession validates the settings and builds the strategy they name; the rest of the session stays.
    const fresh = createSession(this.room, settings);
    this.session = { ...this.session, settings: fresh.settings, strategy: fresh.strategy };
    this.settings = fresh.settings;
    this.opts.logger.info({ robot: this.opts.robotId, settings: next }, "settings applied");
    this.publishState();
  }

  private async run(effect: Effect): Promise<void> {
    const { bus, robotId, logger } = this.opts;
    switch (effect.type) {
      case "move":
        bus.send(topics.move(robotId), effect.move);
        return;
      case "reply":
        bus.send(topics.cmdReply(robotId), effect.reply);
        return;
      case "timer":
        this.arm(effect.at);
        return;
      case "blinker":
        bus.send(topics.robotCtrl(robotId, this.defaultRobot, "blinker"), {
          target: "blinker",
          payload: effect.payload,
          robot: robotId,
        } satisfies Ctrl);
        return;
      case "saveMap": {
        const { room } = this;
        try {
          await this.opts.maps.save({
            room: room.name,
            cols: room.cols,
            rows: room.rows,
            cells: effect.rows,
          });
        } catch (err) {
          logger.error({ err: (err as Error).message }, "could not save the map");
        }
        return;
      }
      case "log": {
        logger[effect.level]({ robot: robotId, ...effect.data }, effect.message);
        const entry: LogEntry = {
          ts: Math.round(this.opts.clock.now()),
          level: effect.level,
          message: effect.message.slice(0, 300),
          ...(effect.data ? { data: effect.data } : {}),
        };
        bus.send(topics.log(robotId), entry);
        return;
      }
    }
  }

  /** Hold one timer, due exactly at `at` (null: none); it sends the session a tick. None once stopped. */
  private arm(at: number | null): void {
    if (this.timer?.at === at && !this.stopped) return;
    this.timer?.handle.cancel();
    this.timer = null;
    if (at === null || this.stopped) return;
    const { clock } = this.opts;
    const handle = clock.timeout(Math.max(0, at - clock.now()), () => {
      this.timer = null;
      this.enqueue(() => ({ type: "tick", now: clock.now() }));
    });
    this.timer = { at, handle };
  }

  /** a sonar reading or ctrl message on this robot's topics that is this robot's (server/fleet/addressedTo.ts) */
  private isMine(robot: string | undefined): boolean {
    return addressedTo(robot, this.opts.robotId);
  }

  private get defaultRobot(): string {
    return this.opts.defaultRobot ?? this.opts.robotId;
  }

  private onLampStatus(status: HueLampStatus): void {
    // A status naming a robot is that robot's own lamp (HUE_LIGHTS); one naming none is the house's lamp.
    if (status.robot !== undefined && status.robot !== this.opts.robotId) return;
    const before = this.lampStatus;
    this.lampStatus = { reachable: status.reachable, error: status.error };
    if (before && before.reachable !== status.reachable)
      void this.run({
        type: "log",
        level: status.reachable ? "info" : "warn",
        message: status.reachable
          ? "the Hue lamp is reachable again"
          : `the Hue lamp is unreachable${status.error ? `: ${status.error}` : ""}; cleaning goes on`,
      });
    this.publishState();
  }

  private async loadMap(): Promise<string[] | null> {
    const { room } = this;
    try {
      const map = await this.opts.maps.load(room.name, room.cols, room.rows);
      return map ? map.cells : null;
    } catch (err) {
      this.opts.logger.error({ err: (err as Error).message }, "could not read the map; starting without it");
      return null;
    }
  }

  /**
   * Retained, and only when something other than the timestamp changed. Serialised once: the text of the
   * state without its timestamp says whether anything changed, and with the timestamp (the last field) added
   * it is what goes out.
   */
  private publishState(): void {
    if (this.settling > 0) return; // dispatch publishes when its effects are done
    const { ts, ...rest } = this.state;
    const key = JSON.stringify(rest);
    if (key === this.lastPublished) return;
    this.lastPublished = key;
    const state: RobotState = { ...rest, ts };
    const json = `${key.slice(0, -1)},"ts":${JSON.stringify(ts)}}`;
    this.opts.bus.send(topics.state(this.opts.robotId), state, { retain: true, json });
    this.opts.onState?.(state);
  }
}
