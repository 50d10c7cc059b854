import { existsSync, readFileSync, renameSync } from "node:fs";
import { z } from "zod";
import type { PublicUser, RoleName, UserRecord } from "../../shared/api.js";
import { ROLE_NAMES, USER_NAME_RE } from "../../shared/api.js";
import type { Db } from "./ConsoleDatabase.js";
import { hashPassword, randomPassword, STRONG_SCRYPT, verifyPassword, type ScryptCost } from "./passwords.js";

/** A refusal a person caused (unknown user, the last admin): the CLI prints it, the API answers 409/404. */
export class UserError extends Error {
  constructor(
    message: string,
    readonly kind: "exists" | "unknown" | "last-admin" | "invalid",
  ) {
    super(message);
    this.name = "UserError";
  }
}

interface Row {
  name: string;
  role: RoleName;
  hash: string;
  created_at: number;
}

/** The JSON file of the first console (before SQLite), imported once. */
const LegacyFileSchema = z.array(
  z.object({ name: z.string().min(1).max(64), role: z.enum(ROLE_NAMES), hash: z.string() }),
);

/**
 * Console users in SQLite: names, roles and scrypt hashes only, never a password. Every read goes to the
 * database, so a change made with `npm run user` while the server runs applies at the next request.
 * Names are compared without case ("Admin" is "admin"). New hashes are made at `cost` (production: the
 * strong default; tests pass a cheap one).
 */
export class UserStore {
  /** A hash of nothing at this store's cost, verified against when a name is unknown (see `verify`). */
  private dummy: Promise<string> | null = null;

  constructor(
    private readonly db: Db,
    private readonly now: () => number,
    private readonly cost: ScryptCost = STRONG_SCRYPT,
  ) {}

  get size(): number {
    return (this.db.prepare("SELECT count(*) AS n FROM users").get() as { n: number }).n;
  }

  /** users.json of the earlier console: import it when the table is still empty, then set it aside. */
  importLegacyFile(file: string): number {
    if (!existsSync(file) || this.size > 0) return 0;
    const parsed = LegacyFileSchema.safeParse(JSON.parse(readFileSync(file, "utf8")));
    if (!parsed.success) throw new Error(`${file}: not a users file; move it away to start without it`);
    const insert = this.db.prepare(
      "INSERT OR IGNORE INTO users (name, role, hash, created_at) VALUES (?, ?, ?, ?)",
    );
    this.db.transaction(() => {
      for (const u of parsed.data) insert.run(u.name, u.role, u.hash, this.now());
    })();
    renameSync(file, `${file}.imported`);
    return parsed.data.length;
  }

  /**
   * First start with no users: create `admin` with the given password, or a random one, which is returned
   * so it can be printed once. Returns null when users already exist.
   */
  async ensureAdmin(password: string | undefined): Promise<{ password: string; generated: boolean } | null> {
    if (this.size > 0) return null;
    const pw = password ?? randomPassword();
    await this.add("admin", pw, "admin");
    return { password: pw, generated: password === undefined };
  }

  async add(name: string, password: string, role: RoleName): Promise<void> {
    if (!USER_NAME_RE.test(name))
      throw new UserError(`user name must be 1-64 letters, digits, '.', '_' or '-'`, "invalid");
    if (this.row(name)) throw new UserError(`user ${name} already exists`, "exists");
    const hash = await hashPassword(password, this.cost);
    const result = this.db
      .prepare("INSERT OR IGNORE INTO users (name, role, hash, created_at) VALUES (?, ?, ?, ?)")
      .run(name, role, hash, this.now());
    if (result.changes === 0) throw new UserError(`user ${name} already exists`, "exists");
  }

  async setPassword(name: string, password: string): Promise<void> {
    this.require(name);
    const hash = await hashPassword(password, this.cost);
    this.db.prepare("UPDATE users SET hash = ? WHERE name = ?").run(hash, name);
  }

  setRole(name: string, role: RoleName): void {
    const user = this.require(name);
    if (user.role === "admin" && role !== "admin") this.keepAnAdmin(name);
    this.db.prepare("UPDATE users SET role = ? WHERE name = ?").run(role, name);
  }

  remove(name: string): void {
    const user = this.require(name);
    if (user.role === "admin") this.keepAnAdmin(name);
    this.db.prepare("DELETE FROM users WHERE name = ?").run(name);
  }

  /** The user when the password is right, else null; unknown names cost the same time as known ones. */
  async verify(name: string, password: string): Promise<PublicUser | null> {
    const user = this.row(name);
    this.dummy ??= hashPassword(randomPassword(), this.cost);
    const ok = await verifyPassword(password, user?.hash ?? (await this.dummy));
    return user && ok ? { name: user.name, role: user.role } : null;
  }

  find(name: string): PublicUser | null {
    const user = this.row(name);
    return user ? { name: user.name, role: user.role } : null;
  }

  list(): UserRecord[] {
    const rows = this.db.prepare("SELECT name, role, created_at FROM users ORDER BY name").all() as Row[];
    return rows.map((r) => ({ name: r.name, role: r.role, createdAt: r.created_at }));
  }

  private row(name: string): Row | undefined {
    return this.db.prepare("SELECT name, role, hash, created_at FROM users WHERE name = ?").get(name) as
      Row | undefined;
  }

  private require(name: string): Row {
    const user = this.row(name);
    if (!user) throw new UserError(`no user ${name}`, "unknown");
    return user;
  }

  /** Somebody must always be able to change settings and users. */
  private keepAnAdmin(leaving: string): void {
    const others = this.db
      .prepare("SELECT count(*) AS n FROM users WHERE role = 'admin' AND name <> ?")
      .get(leaving) as { n: number };
    if (others.n === 0) throw new UserError(`${leaving} is the last admin`, "last-admin");
  }
}
