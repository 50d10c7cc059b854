import { promises as fs } from "node:fs";
import path from "node:path";
import { z } from "zod";
import type { PublicUser, RoleName } from "../../shared/api.js";
import { ROLE_NAMES } from "../../shared/api.js";
import { describeZodError } from "../../shared/validation.js";
import { writeFileAtomic } from "../atomicWrite.js";
import { dummyHash, hashPassword, randomPassword, verifyPassword } from "./passwords.js";

const UserFileSchema = z.array(
  z.object({
    name: z.string().min(1).max(64),
    role: z.enum(ROLE_NAMES),
    hash: z.string().startsWith("scrypt$"),
  }),
);
type StoredUser = z.infer<typeof UserFileSchema>[number];

/**
 * Console users in DATA_DIR/users.json: names, roles and scrypt hashes only, never a password.
 * Written atomically (temp file + rename) so a crash cannot leave a half-written file.
 */
export class UserStore {
  private users: StoredUser[] = [];
  private readonly file: string;

  constructor(dataDir: string) {
    this.file = path.join(dataDir, "users.json");
  }

  async load(): Promise<void> {
    let text: string;
    try {
      text = await fs.readFile(this.file, "utf8");
    } catch (err) {
      if ((err as NodeJS.ErrnoException).code === "ENOENT") return;
      throw err;
    }
    const parsed = UserFileSchema.safeParse(JSON.parse(text));
    if (!parsed.success) throw new Error(`${this.file}: ${describeZodError(parsed.error)}`);
    this.users = parsed.data;
  }

  get size(): number {
    return this.users.length;
  }

  /**
   * First start with no users: create `admin` with the given password, or a random one, which is returned
   * so it can be printed once. Returns null when users already exist.
   */
  async ensureAdmin(password: string | undefined): Promise<{ password: string; generated: boolean } | null> {
    if (this.users.length > 0) return null;
    const pw = password ?? randomPassword();
    await this.add("admin", pw, "admin");
    return { password: pw, generated: password === undefined };
  }

  async add(name: string, password: string, role: RoleName): Promise<void> {
    if (this.users.some((u) => u.name === name)) throw new Error(`user ${name} already exists`);
    this.users.push({ name, role, hash: await hashPassword(password) });
    await this.save();
  }

  /** The user when the password is right, else null; unknown names cost the same time as known ones. */
  async verify(name: string, password: string): Promise<PublicUser | null> {
    const user = this.users.find((u) => u.name === name);
    const ok = await verifyPassword(password, user?.hash ?? (await dummyHash()));
    return user && ok ? { name: user.name, role: user.role } : null;
  }

  find(name: string): PublicUser | null {
    const user = this.users.find((u) => u.name === name);
    return user ? { name: user.name, role: user.role } : null;
  }

  private async save(): Promise<void> {
    await writeFileAtomic(this.file, JSON.stringify(this.users, null, 2), 0o600);
  }
}
