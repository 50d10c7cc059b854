import type { ScryptCost } from "../../server/console/passwords.js";

/**
 * The scrypt cost in-process tests hash passwords at: ~1 ms instead of the strong cost's second, so a login
 * never decides whether a test meets its timeout on a busy machine. Production's cost is pinned by
 * tests/unit/server/console/passwords.test.ts.
 */
export const CHEAP_SCRYPT: ScryptCost = { N: 2 ** 10, r: 8, p: 1 };
