import { chmodSync, mkdirSync } from "node:fs";
import path from "node:path";
import Database from "better-sqlite3";

export type Db = Database.Database;

/**
 * The console's SQLite file (DATA_DIR/console.db): users, sessions, run history, runtime settings. One file,
 * WAL mode so `npm run user` can write while the server reads, migrations by `PRAGMA user_version`.
 */
const MIGRATIONS: readonly string[] = [
  `CREATE TABLE users (
     name TEXT PRIMARY KEY COLLATE NOCASE,
     role TEXT NOT NULL CHECK (role IN ('admin', 'operator')),
     hash TEXT NOT NULL,
     created_at INTEGER NOT NULL
   );
   CREATE TABLE sessions (
     sid TEXT PRIMARY KEY,
     data TEXT NOT NULL,
     expires INTEGER NOT NULL
   );
   CREATE INDEX sessions_expires ON sessions (expires);
   CREATE TABLE runs (
     id INTEGER PRIMARY KEY AUTOINCREMENT,
     robot TEXT NOT NULL,
     room TEXT NOT NULL,
     user TEXT,
     run_started REAL NOT NULL,
     started_at INTEGER NOT NULL,
     ended_at INTEGER,
     outcome TEXT NOT NULL,
     reason TEXT,
     message TEXT,
     coverage REAL NOT NULL,
     duration_ms REAL,
     moves INTEGER NOT NULL,
     bumps INTEGER NOT NULL
   );
   CREATE INDEX runs_robot ON runs (robot, id);
   CREATE TABLE settings (
     robot TEXT PRIMARY KEY,
     json TEXT NOT NULL,
     updated_at INTEGER NOT NULL,
     updated_by TEXT
   );`,
  // a run's recording (DATA_DIR/recordings/{recording}, docs/replay.md) and where the run came from: the
  // robot, an imported run file, or a simulated comparison of strategies
  `ALTER TABLE runs ADD COLUMN recording TEXT;
   ALTER TABLE runs ADD COLUMN source TEXT NOT NULL DEFAULT 'robot';`,
];

/** Open (creating when missing) the console database; `":memory:"` for tests. */
export function openConsoleDatabase(file: string): Db {
  if (file !== ":memory:") mkdirSync(path.dirname(file), { recursive: true });
  const db = new Database(file);
  if (file !== ":memory:") {
    // Password hashes and session ids: readable by this account only, like secrets.json.
    chmodSync(file, 0o600);
    db.pragma("journal_mode = WAL");
  }
  db.pragma("foreign_keys = ON");
  db.pragma("busy_timeout = 5000");
  migrate(db);
  return db;
}

export function consoleDatabaseFile(dataDir: string): string {
  return path.join(dataDir, "console.db");
}

function migrate(db: Db): void {
  const version = db.pragma("user_version", { simple: true }) as number;
  if (version > MIGRATIONS.length)
    throw new Error(`console.db is version ${version}, newer than this program (${MIGRATIONS.length})`);
  for (let v = version; v < MIGRATIONS.length; v++) {
    db.transaction(() => {
      db.exec(MIGRATIONS[v] as string);
      db.pragma(`user_version = ${v + 1}`);
    })();
  }
}
