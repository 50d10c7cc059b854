import type { CmdReply, Move } from "../../../shared/messages.js";

/** What the session asks its shell to do, in order. */
export type Effect =
  /** publish on ddr/{robot}/move */
  | { type: "move"; move: Move }
  /** publish on ddr/{robot}/cmd/reply */
  | { type: "reply"; reply: CmdReply }
  /** ctrlMsg(blinker, …) */
  | { type: "blinker"; payload: "on" | "off" }
  /** x/0 rows, only when a run ends done (R-Map) */
  | { type: "saveMap"; rows: string[] }
  /**
   * hold one timer, due at `at` (clock ms; null: none), and send a tick then; it replaces the timer held
   * before (nextDeadline says when)
   */
  | { type: "timer"; at: number | null }
  /** the event log: "bumped into table at (3,2)" */
  | { type: "log"; level: "info" | "warn"; message: string; data?: Record<string, unknown> };
