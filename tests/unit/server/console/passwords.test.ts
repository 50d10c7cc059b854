import { describe, expect, it } from "vitest";
import { openConsoleDatabase } from "../../../../server/console/ConsoleDatabase.js";
import { hashPassword, STRONG_SCRYPT, verifyPassword } from "../../../../server/console/passwords.js";
import { UserStore } from "../../../../server/console/UserStore.js";
import { CHEAP_SCRYPT } from "../../../helpers/cheapScrypt.js";

describe("password hashes", () => {
  it("production hashes at OWASP's scrypt cost: N=2^17, r=8, p=1", async () => {
    expect(STRONG_SCRYPT).toEqual({ N: 131072, r: 8, p: 1 });
    // A store built as production builds it (server/console/ConsoleRole.ts, server/cli/user.ts: no cost
    // given) writes strong hashes: one real strong hash, on purpose, about a second.
    const db = openConsoleDatabase(":memory:");
    const users = new UserStore(db, () => 0);
    await users.add("olga", "olga-password", "operator");
    const { hash } = db.prepare("SELECT hash FROM users WHERE name = 'olga'").get() as { hash: string };
    expect(hash).toMatch(/^scrypt\$131072\$8\$1\$[A-Za-z0-9+/=]{24}\$[A-Za-z0-9+/=]{44}$/);
    expect(await verifyPassword("olga-password", hash)).toBe(true);
  }, 60_000);

  it("verifies at the cost written in the hash, so raising the cost keeps old hashes valid", async () => {
    const cheap = await hashPassword("pw-1", CHEAP_SCRYPT);
    expect(cheap).toMatch(/^scrypt\$1024\$8\$1\$/);
    expect(await verifyPassword("pw-1", cheap)).toBe(true);
    expect(await verifyPassword("pw-2", cheap)).toBe(false);
    expect(await verifyPassword("pw-1", "plain-text")).toBe(false);
  });

  it("salts every hash", async () => {
    expect(await hashPassword("same", CHEAP_SCRYPT)).not.toBe(await hashPassword("same", CHEAP_SCRYPT));
  });
});
