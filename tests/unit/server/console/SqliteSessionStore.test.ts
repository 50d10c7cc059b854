import type { SessionData } from "express-session";
import { describe, expect, it } from "vitest";
import { VirtualClock } from "../../../../shared/clock.js";
import { openConsoleDatabase } from "../../../../server/console/ConsoleDatabase.js";
import { SqliteSessionStore } from "../../../../server/console/SqliteSessionStore.js";

const session = (user: string | null, maxAge = 60_000) =>
  ({ cookie: { originalMaxAge: maxAge }, ...(user ? { passport: { user } } : {}) }) as unknown as SessionData;

function get(store: SqliteSessionStore, sid: string): Promise<SessionData | null | undefined> {
  return new Promise((resolve, reject) =>
    store.get(sid, (err, s) =>
      err ? reject(err instanceof Error ? err : new Error("store failed")) : resolve(s),
    ),
  );
}

describe("SqliteSessionStore", () => {
  it("keeps a session for its idle time after the last request, on the injected clock", async () => {
    const clock = new VirtualClock(0);
    const ended: string[] = [];
    const store = new SqliteSessionStore(openConsoleDatabase(":memory:"), clock, 60_000, (s) =>
      ended.push(s),
    );
    store.set("a", session("alice"));
    clock.advance(50_000);
    expect(await get(store, "a")).toMatchObject({ passport: { user: "alice" } });
    store.touch("a", session("alice")); // a request: the timeout starts again
    clock.advance(50_000);
    expect(store.userOf("a")).toBe("alice");
    clock.advance(10_001);
    expect(await get(store, "a")).toBeNull();
    expect(ended).toEqual(["a"]);
  });

  it("sweeps expired sessions and ends every session of one user", () => {
    const clock = new VirtualClock(0);
    const ended: string[] = [];
    const store = new SqliteSessionStore(openConsoleDatabase(":memory:"), clock, 60_000, (s) =>
      ended.push(s),
    );
    store.set("old", session("bob", 1000));
    store.set("b1", session("Bob"));
    store.set("b2", session("bob"));
    store.set("c", session("carol"));
    store.set("anon", session(null));
    clock.advance(2000);
    expect(store.sweep()).toEqual(["old"]);
    expect(store.endSessionsOf("bob", "b2").sort()).toEqual(["b1"]); // names compare without case
    expect(store.userOf("b2")).toBe("bob");
    expect(store.userOf("c")).toBe("carol");
    expect(store.userOf("anon")).toBeNull();
    expect(ended).toEqual(["old", "b1"]);
    store.destroy("c");
    expect(store.userOf("c")).toBeNull();
  });
});
