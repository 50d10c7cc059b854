import { spawn, spawnSync, type ChildProcess } from "node:child_process";
import { accessSync, constants } from "node:fs";
import { chmod, copyFile, mkdtemp, rm, writeFile } from "node:fs/promises";
import net from "node:net";
import os from "node:os";
import path from "node:path";

/** What a test says when it needs Mosquitto and the machine has none (.ci/run installs it). */
export const MOSQUITTO_MISSING =
  "mosquitto is not installed (Debian package mosquitto): apt-get install -y mosquitto";

/** An executable on PATH or, since /usr/sbin is often off a user's PATH, in /usr/sbin and /usr/bin. */
export function findExecutable(name: string): string | null {
  const dirs = [...(process.env.PATH ?? "").split(path.delimiter).filter(Boolean), "/usr/sbin", "/usr/bin"];
  for (const dir of dirs) {
    const file = path.join(dir, name);
    try {
      accessSync(file, constants.X_OK);
      return file;
    } catch {
      // not here
    }
  }
  return null;
}

export interface MosquittoOptions {
  /** the accounts; none: anonymous clients are allowed */
  users?: Array<{ username: string; password: string }>;
  /** PEM files: the listener speaks TLS only (mqtts://) with this server certificate */
  tls?: { cafile: string; certfile: string; keyfile: string };
  /** listen on this port (to come back where a killed one was); default a free one */
  port?: number;
  /** send each message at once (set_tcp_nodelay): no Nagle delay between its copies to the subscribers */
  noDelay?: boolean;
}

export interface RunningMosquitto {
  url: string;
  port: number;
  /** true when clients must log in (mosquitto_passwd was there to write the password file) */
  authenticated: boolean;
  /** what it printed, for failure messages */
  output(): string;
  stop(): Promise<void>;
  /** SIGKILL, as a crash: no goodbye to the clients, nothing kept; resolves once it has exited */
  kill(): Promise<void>;
}

/**
 * A real Mosquitto on a free port of 127.0.0.1, no persistence. Mosquitto cannot listen on port 0, so a
 * port is picked by binding one and closing it, and another is tried when someone took it in between.
 * Run as root, Mosquitto drops to its own user: its directory (in the system's temp directory, removed at
 * stop) and files are made readable to it.
 */
export async function startMosquitto(opts: MosquittoOptions = {}): Promise<RunningMosquitto> {
  const bin = findExecutable("mosquitto");
  if (!bin) throw new Error(MOSQUITTO_MISSING);
  const dir = await mkdtemp(path.join(os.tmpdir(), "ddr-mosquitto-"));
  await chmod(dir, 0o755);
  const passwd = findExecutable("mosquitto_passwd");
  const users = opts.users ?? [];
  const authenticated = users.length > 0 && passwd !== null;
  const passwordFile = path.join(dir, "passwd");
  if (authenticated && passwd) {
    for (const [i, u] of users.entries()) {
      const args = [...(i === 0 ? ["-c"] : []), "-b", passwordFile, u.username, u.password];
      const made = spawnSync(passwd, args, { encoding: "utf8" });
      if (made.status !== 0) throw new Error(`mosquitto_passwd failed: ${made.stderr || made.stdout}`);
    }
    await chmod(passwordFile, 0o644);
  }
  const tlsLines: string[] = [];
  for (const [key, file] of Object.entries(opts.tls ?? {})) {
    const copy = path.join(dir, `${key}.pem`);
    await copyFile(file, copy);
    await chmod(copy, 0o644);
    tlsLines.push(`${key} ${copy}`);
  }
  for (let attempt = 1; ; attempt++) {
    const port = opts.port ?? (await freePort());
    const conf = path.join(dir, "mosquitto.conf");
    await writeFile(
      conf,
      [
        `listener ${port} 127.0.0.1`,
        `allow_anonymous ${authenticated ? "false" : "true"}`,
        ...(authenticated ? [`password_file ${passwordFile}`] : []),
        ...tlsLines,
        "persistence false",
        ...(opts.noDelay ? ["set_tcp_nodelay true"] : []),
        "log_dest stderr",
        "",
      ].join("\n"),
      { mode: 0o644 },
    );
    const child = spawn(bin, ["-c", conf], { stdio: ["ignore", "pipe", "pipe"] });
    let output = "";
    child.stdout.on("data", (c: Buffer) => (output += c.toString()));
    child.stderr.on("data", (c: Buffer) => (output += c.toString()));
    // Its log may sit in a pipe buffer until it exits: it is up when its port answers.
    const outcome = await new Promise<"up" | "in-use" | "failed">((resolve) => {
      let exited = false;
      // never left running when it does not come up (a hook timeout would not stop it)
      const deadline = setTimeout(() => child.kill("SIGKILL"), 20_000);
      child.once("exit", () => {
        exited = true;
        clearTimeout(deadline);
        resolve(/Address already in use/.test(output) ? "in-use" : "failed");
      });
      const probe = () => {
        if (exited) return;
        const socket = net.connect(port, "127.0.0.1");
        socket.once("connect", () => {
          socket.destroy();
          clearTimeout(deadline);
          if (!exited) resolve("up");
        });
        socket.once("error", () => {
          socket.destroy();
          setTimeout(probe, 20);
        });
      };
      probe();
    });
    if (outcome === "up")
      return running(child, port, authenticated, () => output, dir, opts.tls !== undefined);
    if (outcome === "in-use" && attempt < 5 && opts.port === undefined) continue;
    await rm(dir, { recursive: true, force: true });
    throw new Error(`mosquitto did not start on port ${port}:\n${output}`);
  }
}

function running(
  child: ChildProcess,
  port: number,
  authenticated: boolean,
  output: () => string,
  dir: string,
  tls: boolean,
): RunningMosquitto {
  return {
    url: `${tls ? "mqtts" : "mqtt"}://127.0.0.1:${port}`,
    port,
    authenticated,
    output,
    stop: async () => {
      await stopProcess(child);
      await rm(dir, { recursive: true, force: true });
    },
    kill: async () => {
      if (child.exitCode === null && child.signalCode === null) {
        const gone = new Promise((resolve) => child.once("exit", resolve));
        child.kill("SIGKILL");
        await gone;
      }
      await rm(dir, { recursive: true, force: true });
    },
  };
}

/** SIGTERM, then SIGKILL if it has not gone within `graceMs` (real time); resolves once it has exited. */
export function stopProcess(child: ChildProcess, graceMs = 5000): Promise<void> {
  if (child.exitCode !== null || child.signalCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    const kill = setTimeout(() => child.kill("SIGKILL"), graceMs);
    child.once("exit", () => {
      clearTimeout(kill);
      resolve();
    });
    child.kill("SIGTERM");
  });
}

/** A port that was free a moment ago: bind port 0, read it, close. */
export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address() as net.AddressInfo;
      server.close(() => resolve(port));
    });
  });
}
