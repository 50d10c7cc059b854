import { spawn } from "node:child_process";

/** One command of a test script (test:quick, npm test). */
export interface Step {
  name: string;
  cmd: string;
  args: string[];
}

/**
 * Runs one step and resolves whether it passed. Its output is buffered when `buffered` (a step beside
 * another: printed whole when it ends, not interleaved), else passed through; either way a line with its
 * time follows, prefixed with `label`.
 */
export function runStep(label: string, step: Step, buffered: boolean): Promise<boolean> {
  const started = performance.now();
  return new Promise((resolve) => {
    const child = spawn(step.cmd, step.args, { stdio: buffered ? ["ignore", "pipe", "pipe"] : "inherit" });
    const out: Buffer[] = [];
    let settled = false;
    child.stdout?.on("data", (b: Buffer) => out.push(b));
    child.stderr?.on("data", (b: Buffer) => out.push(b));
    const done = (ok: boolean) => {
      if (settled) return; // a spawn error may be followed by "close"
      settled = true;
      process.stdout.write(Buffer.concat(out));
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      process.stdout.write(`${label}: ${step.name} ${ok ? "passed" : "FAILED"} in ${seconds} s\n`);
      resolve(ok);
    };
    child.on("error", (err) => {
      out.push(Buffer.from(`${err.message}\n`));
      done(false);
    });
    child.on("close", (code) => done(code === 0));
  });
}

/** Runs `steps` one after the other, each buffered when `buffered`; resolves whether all passed (all run). */
export async function runSteps(label: string, steps: readonly Step[], buffered: boolean): Promise<boolean> {
  let ok = true;
  for (const step of steps) ok = (await runStep(label, step, buffered)) && ok;
  return ok;
}
