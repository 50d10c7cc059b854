import session, { type SessionData } from "express-session";
import type { Clock } from "../../shared/clock.js";
import type { Db } from "./ConsoleDatabase.js";

type Callback = (err?: unknown) => void;

interface Row {
  data: string;
  expires: number;
}

/**
 * express-session's store in the console's SQLite file, so a restart keeps people logged in. A session
 * lives `cookie.originalMaxAge` (the idle timeout) from its last request, measured on the injected clock;
 * an expired one reads as absent and is deleted. `onEnded` hears every session that ends here (expiry, a
 * removed user), so its MQTT connections can be closed too.
 */
export class SqliteSessionStore extends session.Store {
  constructor(
    private readonly db: Db,
    private readonly clock: Clock,
    private readonly idleMs: number,
    private readonly onEnded: (sid: string) => void = () => undefined,
  ) {
    super();
  }

  override get(sid: string, callback: (err: unknown, session?: SessionData | null) => void): void {
    try {
      callback(null, this.read(sid));
    } catch (err) {
      callback(err);
    }
  }

  override set(sid: string, sess: SessionData, callback?: Callback): void {
    this.run(callback, () => {
      this.db
        .prepare(
          `INSERT INTO sessions (sid, data, expires) VALUES (?, ?, ?)
           ON CONFLICT (sid) DO UPDATE SET data = excluded.data, expires = excluded.expires`,
        )
        .run(sid, JSON.stringify(sess), this.expiry(sess));
    });
  }

  override touch(sid: string, sess: SessionData, callback?: Callback): void {
    this.run(callback, () => {
      this.db.prepare("UPDATE sessions SET expires = ? WHERE sid = ?").run(this.expiry(sess), sid);
    });
  }

  override destroy(sid: string, callback?: Callback): void {
    this.run(callback, () => {
      this.db.prepare("DELETE FROM sessions WHERE sid = ?").run(sid);
    });
  }

  override length(callback: (err: unknown, length?: number) => void): void {
    try {
      const row = this.db
        .prepare("SELECT count(*) AS n FROM sessions WHERE expires > ?")
        .get(this.clock.now());
      callback(null, (row as { n: number }).n);
    } catch (err) {
      callback(err);
    }
  }

  override clear(callback?: Callback): void {
    this.run(callback, () => {
      this.db.prepare("DELETE FROM sessions").run();
    });
  }

  /** the user logged in with session `sid`, or null when it has expired, ended, or is not logged in */
  userOf(sid: string): string | null {
    const user = (this.read(sid) as { passport?: { user?: unknown } } | null)?.passport?.user;
    return typeof user === "string" ? user : null;
  }

  /** Delete the expired sessions; returns their ids (each also told to `onEnded`). */
  sweep(): string[] {
    const rows = this.db
      .prepare("DELETE FROM sessions WHERE expires <= ? RETURNING sid")
      .all(this.clock.now()) as Array<{ sid: string }>;
    for (const { sid } of rows) this.onEnded(sid);
    return rows.map((r) => r.sid);
  }

  /** End every session of one user (removed, or given a new password); returns their ids. */
  endSessionsOf(user: string, except?: string): string[] {
    const rows = this.db
      .prepare(
        `DELETE FROM sessions
         WHERE json_extract(data, '$.passport.user') = ? COLLATE NOCASE AND sid <> ?
         RETURNING sid`,
      )
      .all(user, except ?? "") as Array<{ sid: string }>;
    for (const { sid } of rows) this.onEnded(sid);
    return rows.map((r) => r.sid);
  }

  private read(sid: string): SessionData | null {
    const row = this.db.prepare("SELECT data, expires FROM sessions WHERE sid = ?").get(sid) as
      Row | undefined;
    if (!row) return null;
    if (row.expires <= this.clock.now()) {
      this.db.prepare("DELETE FROM sessions WHERE sid = ?").run(sid);
      this.onEnded(sid);
      return null;
    }
    return JSON.parse(row.data) as SessionData;
  }

  private expiry(sess: SessionData): number {
    return this.clock.now() + (sess.cookie.originalMaxAge ?? this.idleMs);
  }

  private run(callback: Callback | undefined, work: () => void): void {
    try {
      work();
      callback?.();
    } catch (err) {
      callback?.(err);
    }
  }
}
