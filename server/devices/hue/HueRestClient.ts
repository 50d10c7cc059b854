import axios, { type AxiosInstance } from "axios";
import type { Clock } from "../../../shared/clock.js";
import type { HueLightStateBody } from "./hueApi.js";
import { parseHueResponse, type HueAnswer } from "./parseHueResponse.js";

export interface HueRestClientOptions {
  /** http://bridge-address (no path) */
  bridgeUrl: string;
  /** the whitelisted user; not needed to pair */
  username?: string;
  /** the request timeout runs on this clock, so tests reach it by moving virtual time */
  clock: Clock;
  /** ms of `clock` time before a request is abandoned */
  timeoutMs: number;
}

/** A bridge answer, or why there was none. Never thrown: the adapter decides what a failure means. */
export type HueCall =
  HueAnswer | { kind: "timeout" } | { kind: "network"; reason: string } | { kind: "aborted" };

/**
 * The Hue v1 REST API over axios: one method per call this system makes. I/O never throws: every outcome,
 * including a bridge that is down or silent, comes back as a value. `abortAll()` ends what is in flight.
 */
export class HueRestClient {
  private readonly http: AxiosInstance;
  private readonly inFlight = new Set<AbortController>();

  constructor(private readonly opts: HueRestClientOptions) {
    this.http = axios.create({
      baseURL: opts.bridgeUrl.replace(/\/+$/, ""),
      // A bridge lives on the LAN: never through an HTTP(S)_PROXY from the environment.
      proxy: false,
      maxRedirects: 0,
      responseType: "text",
      // Hue answers errors with 200; other statuses are read, not thrown.
      validateStatus: () => true,
      headers: { "content-type": "application/json" },
    });
  }

  /** PUT /api/{user}/lights/{id}/state */
  setLightState(light: string, body: HueLightStateBody): Promise<HueCall> {
    return this.call("PUT", `${this.userPath()}/lights/${encodeURIComponent(light)}/state`, body);
  }

  /** GET /api/{user}/lights/{id} */
  getLight(light: string): Promise<HueCall> {
    return this.call("GET", `${this.userPath()}/lights/${encodeURIComponent(light)}`);
  }

  /** POST /api {"devicetype"}: creates a user while the link button is pressed (Hue error 101 otherwise) */
  createUser(devicetype: string): Promise<HueCall> {
    return this.call("POST", "/api", { devicetype });
  }

  /** requests in flight */
  get pending(): number {
    return this.inFlight.size;
  }

  abortAll(): void {
    for (const c of this.inFlight) c.abort();
    this.inFlight.clear();
  }

  private userPath(): string {
    // A programming error, not an I/O outcome: only pairing runs without a username, and it needs none.
    if (!this.opts.username) throw new Error("no Hue username configured");
    return `/api/${encodeURIComponent(this.opts.username)}`;
  }

  private async call(method: "GET" | "PUT" | "POST", url: string, body?: unknown): Promise<HueCall> {
    const controller = new AbortController();
    let timedOut = false;
    const timer = this.opts.clock.timeout(this.opts.timeoutMs, () => {
      timedOut = true;
      controller.abort();
    });
    this.inFlight.add(controller);
    try {
      const res = await this.http.request<string>({
        method,
        url,
        data: body === undefined ? undefined : JSON.stringify(body),
        signal: controller.signal,
      });
      const retryAfter = res.headers["retry-after"] as unknown;
      return parseHueResponse(
        res.status,
        String(res.data ?? ""),
        typeof retryAfter === "string" ? retryAfter : null,
      );
    } catch (err) {
      if (timedOut) return { kind: "timeout" };
      if (axios.isCancel(err)) return { kind: "aborted" };
      const e = err as { code?: string; message?: string };
      return { kind: "network", reason: e.code ?? e.message ?? "request failed" };
    } finally {
      timer.cancel();
      this.inFlight.delete(controller);
    }
  }
}
