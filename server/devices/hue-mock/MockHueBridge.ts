import http from "node:http";
import type { AddressInfo } from "node:net";
import express, { type NextFunction, type Request, type Response } from "express";
import type { Logger } from "../../../shared/logger.js";
import type { HueMockLights } from "../../../shared/messages.js";
import { HueBridgeModel, type HueBridgeModelOptions } from "./HueBridgeModel.js";

export interface MockHueBridgeOptions extends HueBridgeModelOptions {
  host: string;
  /** 0: a random free port (tests) */
  port: number;
  logger: Logger;
}

/**
 * How many requests the log keeps, newest last. The embedded bridge runs in the product too (no
 * HUE_BRIDGE_URL): a blinking lamp makes two requests a second, so an unbounded log grows for ever.
 */
export const REQUEST_LOG_SIZE = 1000;

export interface RecordedRequest {
  method: string;
  path: string;
  body: string;
  /** clock time it arrived */
  at: number;
}

/**
 * An embedded Philips Hue bridge over HTTP, so the lamp works with no hardware and tests talk real HTTP.
 * The rules are HueBridgeModel's; this adds the server, a request log (the last REQUEST_LOG_SIZE), and two
 * test switches: `hangNext` (requests that never get an answer) and stop/start on the same port (a bridge
 * that goes away and returns).
 * Besides the v1 API, `POST /linkbutton` presses the link button (the console's button uses MQTT).
 */
export class MockHueBridge {
  readonly model: HueBridgeModel;
  readonly requests: RecordedRequest[] = [];
  private server: http.Server | null = null;
  private boundPort: number;
  private hang = 0;
  private readonly held = new Set<Response>();

  constructor(private readonly opts: MockHueBridgeOptions) {
    this.model = new HueBridgeModel(opts);
    this.boundPort = opts.port;
  }

  get port(): number {
    return this.boundPort;
  }

  get url(): string {
    const host = this.opts.host === "0.0.0.0" || this.opts.host === "::" ? "127.0.0.1" : this.opts.host;
    return `http://${host}:${this.boundPort}`;
  }

  /** Listen; after a stop it listens on the same port again. Resolves with the port. */
  async start(): Promise<number> {
    const server = http.createServer(this.app());
    await new Promise<void>((resolve, reject) => {
      server.once("error", reject);
      server.listen(this.boundPort, this.opts.host, () => resolve());
    });
    this.server = server;
    this.boundPort = (server.address() as AddressInfo).port;
    this.opts.logger.info({ url: this.url }, "mock Hue bridge ready");
    return this.boundPort;
  }

  async stop(): Promise<void> {
    const server = this.server;
    this.server = null;
    for (const res of this.held) res.destroy();
    this.held.clear();
    if (!server) return;
    server.closeAllConnections();
    await new Promise<void>((resolve) => server.close(() => resolve()));
  }

  /** requests held unanswered by hangNext, right now */
  get stalled(): number {
    return this.held.size;
  }

  /** the next `count` requests are read and never answered (a bridge that stalls) */
  hangNext(count = 1): void {
    this.hang += count;
  }

  /** what the console shows of the bridge */
  snapshot(ts: number): HueMockLights {
    return {
      lights: [...this.model.lights.values()].map((l) => ({
        id: l.id,
        name: l.name,
        on: l.state.on,
        bri: l.state.bri,
        reachable: l.state.reachable,
      })),
      linkButton: this.model.linkButtonPressed,
      ts: Math.max(0, Math.round(ts)),
    };
  }

  private app(): express.Express {
    const app = express();
    app.disable("x-powered-by");
    // Raw text whatever the content type: Hue clients often send none, and Hue judges bad JSON itself (error 2).
    app.use(express.text({ type: () => true, limit: "16kb" }));
    app.post("/linkbutton", (_req, res) => {
      this.model.pressLinkButton();
      res.json({ linkbutton: true });
    });
    app.use((req: Request, res: Response) => {
      const body = typeof req.body === "string" ? req.body : "";
      this.requests.push({ method: req.method, path: req.path, body, at: this.opts.clock.now() });
      if (this.requests.length > REQUEST_LOG_SIZE)
        this.requests.splice(0, this.requests.length - REQUEST_LOG_SIZE);
      if (this.hang > 0) {
        this.hang--;
        this.held.add(res);
        res.on("close", () => this.held.delete(res));
        return;
      }
      if (req.path !== "/api" && !req.path.startsWith("/api/")) {
        res.status(404).json({ error: `no resource ${req.path.slice(0, 80)}` });
        return;
      }
      const reply = this.model.handle(req.method, req.path, body);
      res
        .status(reply.status)
        .set(reply.headers ?? {})
        .json(reply.body);
    });
    app.use((err: Error & { status?: number }, _req: Request, res: Response, _next: NextFunction) => {
      res.status(err.status ?? 500).json({ error: err.status ? err.message : "internal error" });
    });
    return app;
  }
}
