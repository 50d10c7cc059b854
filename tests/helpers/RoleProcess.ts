import { spawn, type ChildProcess } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import type { ChildBuild } from "./childBuild.js";
import { stopProcess } from "./Mosquitto.js";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");

/** The machine-readable line server/main.ts prints once its roles are up. */
export interface ReadyLine {
  roles: string[];
  robots: string[];
  ports: { http: number; mqtt: number; sim: number; sims: Record<string, number>; hueMock: number | null };
}

export interface RoleProcess {
  name: string;
  /** the environment it was given (to start it again) */
  env: Record<string, string>;
  ready: ReadyLine;
  child: ChildProcess;
  /** stdout and stderr so far (the tail goes into failure messages) */
  output(): string;
  /** SIGTERM (a clean stop: presence offline), then SIGKILL after a grace period */
  stop(): Promise<void>;
  /** SIGKILL: the process dies without a word, as in a crash (the broker sends its wills) */
  kill(): Promise<void>;
}

/**
 * `npm start` as a child process (`main`: server/main.ts built by buildChild) with only the given environment
 * (and PATH/HOME): resolves once it prints its ready line, rejects with its output if it exits or stays silent.
 */
export function startRoleProcess(
  main: ChildBuild,
  name: string,
  env: Record<string, string>,
  timeoutMs = 90_000,
): Promise<RoleProcess> {
  const child = spawn(process.execPath, [main.entry], {
    cwd: ROOT,
    env: { PATH: process.env.PATH ?? "/usr/bin:/bin", HOME: process.env.HOME ?? "/tmp", ...env },
    stdio: ["ignore", "pipe", "pipe"],
  });
  let output = "";
  child.stdout.on("data", (c: Buffer) => (output += c.toString()));
  child.stderr.on("data", (c: Buffer) => (output += c.toString()));
  const tail = () => output.split("\n").slice(-40).join("\n");
  return new Promise((resolve, reject) => {
    const fail = (why: string) => {
      clearTimeout(timer);
      child.kill("SIGKILL");
      reject(new Error(`${name}: ${why}\n${tail()}`));
    };
    const timer = setTimeout(() => fail(`no ready line within ${timeoutMs} ms`), timeoutMs);
    const onExit = (code: number | null, signal: string | null) =>
      fail(`exited (${code ?? signal}) before ready`);
    child.once("exit", onExit);
    const onData = () => {
      const m = /^DDR Cleaner ready (\{.*\})$/m.exec(output);
      if (!m?.[1]) return;
      clearTimeout(timer);
      child.removeListener("exit", onExit);
      child.stdout.removeListener("data", onData);
      resolve({
        name,
        env,
        ready: JSON.parse(m[1]) as ReadyLine,
        child,
        output: () => output,
        stop: () => stopProcess(child),
        kill: () => {
          if (child.exitCode !== null || child.signalCode !== null) return Promise.resolve();
          return new Promise<void>((done) => {
            child.once("exit", () => done());
            child.kill("SIGKILL");
          });
        },
      });
    };
    child.stdout.on("data", onData);
  });
}

/** tail of every process's output, for a failure message */
export function outputs(processes: Array<{ name: string; output(): string }>, lines = 25): string {
  return processes.map((p) => `--- ${p.name}\n${p.output().split("\n").slice(-lines).join("\n")}`).join("\n");
}
