import { mkdtempSync, writeFileSync, existsSync } from "node:fs";
import os from "node:os";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { openConsoleDatabase } from "../../../../server/console/ConsoleDatabase.js";
import { hashPassword } from "../../../../server/console/passwords.js";
import { UserStore } from "../../../../server/console/UserStore.js";
import { CHEAP_SCRYPT } from "../../../helpers/cheapScrypt.js";

describe("UserStore", () => {
  it("stores scrypt hashes only, verifies, and compares names without case", async () => {
    const db = openConsoleDatabase(":memory:");
    const users = new UserStore(db, () => 42, CHEAP_SCRYPT);
    expect(await users.ensureAdmin("first-admin-pw")).toEqual({
      password: "first-admin-pw",
      generated: false,
    });
    expect(await users.ensureAdmin(undefined)).toBeNull();
    await users.add("Olga", "olga-password", "operator");
    await expect(users.add("olga", "whatever-pw", "admin")).rejects.toThrow(/already exists/);
    expect(await users.verify("olga", "olga-password")).toEqual({ name: "Olga", role: "operator" });
    expect(await users.verify("olga", "wrong")).toBeNull();
    expect(await users.verify("nobody", "wrong")).toBeNull();
    const row = db.prepare("SELECT hash FROM users WHERE name = 'Olga'").get() as { hash: string };
    expect(row.hash).toMatch(/^scrypt\$1024\$8\$1\$/); // the cost it was given
    expect(row.hash).not.toContain("olga-password");
    expect(users.list()).toEqual([
      { name: "admin", role: "admin", createdAt: 42 },
      { name: "Olga", role: "operator", createdAt: 42 },
    ]);
  });

  it("always keeps an admin", async () => {
    const users = new UserStore(openConsoleDatabase(":memory:"), () => 0, CHEAP_SCRYPT);
    await users.ensureAdmin("first-admin-pw");
    expect(() => users.remove("admin")).toThrow(/last admin/);
    expect(() => users.setRole("admin", "operator")).toThrow(/last admin/);
    expect(() => users.remove("nobody")).toThrow(/no user nobody/);
  });

  it("imports the users.json of the first console once, then sets it aside", async () => {
    const dir = mkdtempSync(path.join(os.tmpdir(), "ddr-users-"));
    const file = path.join(dir, "users.json");
    writeFileSync(
      file,
      JSON.stringify([
        { name: "admin", role: "admin", hash: await hashPassword("old-pw-123", CHEAP_SCRYPT) },
      ]),
    );
    const users = new UserStore(openConsoleDatabase(":memory:"), () => 0, CHEAP_SCRYPT);
    expect(users.importLegacyFile(file)).toBe(1);
    expect(existsSync(file)).toBe(false);
    expect(existsSync(`${file}.imported`)).toBe(true);
    expect(await users.verify("admin", "old-pw-123")).toEqual({ name: "admin", role: "admin" });
    expect(users.importLegacyFile(file)).toBe(0);
  });
});
