import { spawn } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { buildChild, type ChildBuild } from "../../helpers/childBuild.js";
import { startConsoleSystem, type ConsoleSystem } from "./harness.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../../..");

interface Run {
  code: number | null;
  stdout: string;
  stderr: string;
}

/** `npm run user -- …` as its own process (server/cli/user.ts built) on the system's DATA_DIR, `stdin` piped in. */
function user(cli: ChildBuild, dataDir: string, args: string[], stdin = ""): Promise<Run> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [cli.entry, ...args], {
      cwd: ROOT,
      env: { ...process.env, DATA_DIR: dataDir, LOG_LEVEL: "silent" },
    });
    let stdout = "";
    let stderr = "";
    child.stdout.on("data", (c: Buffer) => (stdout += c.toString()));
    child.stderr.on("data", (c: Buffer) => (stderr += c.toString()));
    child.once("error", reject);
    child.once("exit", (code) => resolve({ code, stdout, stderr }));
    child.stdin.end(stdin);
  });
}

/**
 * The user CLI against a running console: its changes apply at the server's next request. Each CLI run is a
 * process of its own (a second on a busy machine), and a test runs up to three, so the tests get three
 * minutes each: at load 23 one took 60 s when each started through tsx.
 */
describe("npm run user", { timeout: 180_000 }, () => {
  let t: ConsoleSystem;
  let cli: ChildBuild;

  beforeAll(async () => {
    [t, cli] = await Promise.all([startConsoleSystem(), buildChild("server/cli/user.ts")]);
  });
  afterAll(async () => {
    await Promise.all([t?.stop(), cli?.remove()]);
  });

  it("adds a user with the password from stdin, and the running console lets them in", async () => {
    const added = await user(cli, t.dataDir, ["add", "carla", "--role", "operator"], "carla-password\n");
    expect(added).toMatchObject({ code: 0, stdout: "added carla (operator)\n" });
    const session = await t.login("carla", "carla-password");
    expect((await session.json<{ user: unknown }>("GET", "/api/session")).body.user).toEqual({
      name: "carla",
      role: "operator",
    });
    const list = await user(cli, t.dataDir, ["list"]);
    expect(list.code).toBe(0);
    expect(list.stdout).toMatch(/^admin\s+admin\s/m);
    expect(list.stdout).toMatch(/^carla\s+operator\s/m);
    expect(list.stdout).not.toMatch(/scrypt|carla-password/);
  });

  it("never takes a password from the command line, and refuses a short one", async () => {
    const [argv, short, unknown] = await Promise.all([
      user(cli, t.dataDir, ["add", "dave", "--password", "dave-password"]),
      user(cli, t.dataDir, ["add", "dave"], "short\n"),
      user(cli, t.dataDir, ["frobnicate"]),
    ]);
    expect(argv.code).toBe(2);
    expect(argv.stderr).toMatch(/never taken from the command line/);
    expect(short.code).toBe(2);
    expect(short.stderr).toMatch(/at least 8 characters/);
    expect(unknown.code).toBe(2);
    expect((await t.client().login("dave", "dave-password")).status).toBe(401);
  });

  it("changes a password (ending the user's sessions) and removes users, but never the last admin", async () => {
    const before = await t.login("carla", "carla-password");
    const changed = await user(cli, t.dataDir, ["passwd", "carla"], "carla-new-password\n");
    expect(changed.code).toBe(0);
    expect(changed.stdout).toMatch(/password of carla changed; \d session\(s\) ended/);
    expect((await before.request("GET", "/api/session")).status).toBe(401);
    expect((await t.client().login("carla", "carla-password")).status).toBe(401);
    expect((await t.client().login("carla", "carla-new-password")).status).toBe(200);

    expect(await user(cli, t.dataDir, ["remove", "carla"])).toMatchObject({ code: 0 });
    expect((await t.client().login("carla", "carla-new-password")).status).toBe(401);
    const last = await user(cli, t.dataDir, ["remove", "admin"]);
    expect(last.code).toBe(1);
    expect(last.stderr).toMatch(/admin is the last admin/);
  });
});
