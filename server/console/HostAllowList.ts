import type { RequestHandler } from "express";
import type { NetworkInterfaceInfo } from "node:os";
import { HttpError } from "./errors.js";

/** What the machine says about itself (os.hostname(), os.networkInterfaces()), passed in by the caller. */
export interface MachineNames {
  hostname: string;
  interfaces: NodeJS.Dict<NetworkInterfaceInfo[]>;
}

const LOOPBACK_NAMES = ["localhost", "127.0.0.1", "::1"];
const ANY_ADDRESS = new Set(["0.0.0.0", "::", ""]);

/**
 * The host names the console answers to (DNS rebinding: a page of evil.example whose name is made to point
 * at 127.0.0.1 reaches the console from the victim's browser, same-origin as far as the browser can tell,
 * but it still sends `Host: evil.example`). A request naming any other host is refused with 421
 * Misdirected Request before anything else looks at it; the WebSocket upgrade likewise.
 */
export class HostAllowList {
  private readonly names: ReadonlySet<string>;

  constructor(names: Iterable<string>) {
    this.names = new Set([...names].map(normalise));
  }

  /**
   * ALLOWED_HOSTS unset: the local names and the addresses the console listens on: the loopback names,
   * this machine's hostname (and `.local`), and the bound address, or every interface's address when it
   * listens on all of them.
   */
  static forBind(bindHost: string, machine: MachineNames): HostAllowList {
    const names = [...LOOPBACK_NAMES, machine.hostname, `${machine.hostname}.local`];
    if (ANY_ADDRESS.has(bindHost))
      for (const list of Object.values(machine.interfaces))
        for (const info of list ?? []) names.push(info.address);
    else names.push(bindHost);
    return new HostAllowList(names);
  }

  /** Whether a Host header (`name`, `name:port`, `[v6]:port`) names one of the allowed hosts. */
  allows(hostHeader: string | undefined): boolean {
    if (!hostHeader) return false;
    const m = /^(\[[^\]]*\]|[^:]*)(?::\d{1,5})?$/.exec(hostHeader.trim());
    return m?.[1] !== undefined && this.names.has(normalise(m[1]));
  }

  list(): string[] {
    return [...this.names];
  }

  middleware(): RequestHandler {
    return (req, _res, next) => {
      if (this.allows(req.headers.host)) return next();
      const shown = JSON.stringify((req.headers.host ?? "").slice(0, 80));
      next(
        new HttpError(
          421,
          `this console does not answer to host ${shown}; add it to ALLOWED_HOSTS to reach it by that name`,
        ),
      );
    };
  }
}

function normalise(name: string): string {
  const n = name.trim().toLowerCase();
  return n.startsWith("[") && n.endsWith("]") ? n.slice(1, -1) : n.replace(/\.$/, "");
}
