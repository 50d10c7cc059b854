import { randomBytes, scrypt as scryptCb, timingSafeEqual } from "node:crypto";

/** scrypt's work factors: N (CPU/memory cost, a power of two), r (block size), p (parallelism). */
export interface ScryptCost {
  N: number;
  r: number;
  p: number;
}

/**
 * OWASP's recommended scrypt cost (N=2^17, r=8, p=1: ~128 MiB and about a second per hash on a small
 * machine). Every production path uses it; only tests pass a cheaper one, so a suite does not pay a second
 * per login.
 */
export const STRONG_SCRYPT: ScryptCost = { N: 2 ** 17, r: 8, p: 1 };

const KEY_LEN = 32;

function scrypt(password: string, salt: Buffer, cost: ScryptCost): Promise<Buffer> {
  // maxmem above the strong cost's 128·N·r bytes, so Node does not refuse it.
  const maxmem = Math.max(32 * 1024 * 1024, 256 * cost.N * cost.r);
  return new Promise((resolve, reject) =>
    scryptCb(password, salt, KEY_LEN, { ...cost, maxmem }, (err, key) => (err ? reject(err) : resolve(key))),
  );
}

/**
 * A password hash: scrypt with a 16-byte random salt, stored as `scrypt$N$r$p$salt$hash` (base64), so the
 * cost can be raised later without breaking old hashes.
 */
export async function hashPassword(password: string, cost: ScryptCost = STRONG_SCRYPT): Promise<string> {
  const salt = randomBytes(16);
  const key = await scrypt(password, salt, cost);
  return ["scrypt", cost.N, cost.r, cost.p, salt.toString("base64"), key.toString("base64")].join("$");
}

/** Whether `password` matches `stored`, at the cost written in `stored`. */
export async function verifyPassword(password: string, stored: string): Promise<boolean> {
  const parts = stored.split("$");
  if (parts.length !== 6 || parts[0] !== "scrypt") return false;
  const [, n, r, p, salt, hash] = parts as [string, string, string, string, string, string];
  const expected = Buffer.from(hash, "base64");
  const key = await scrypt(password, Buffer.from(salt, "base64"), {
    N: Number(n),
    r: Number(r),
    p: Number(p),
  });
  return key.length === expected.length && timingSafeEqual(key, expected);
}

export function randomPassword(): string {
  return randomBytes(12).toString("base64url");
}
