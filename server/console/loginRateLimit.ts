import type { Request, RequestHandler } from "express";
import { rateLimit, type AugmentedRequest } from "express-rate-limit";
import type { Clock } from "../../shared/clock.js";
import type { Logger } from "../../shared/logger.js";
import { ClockRateLimitStore, type WhenFull } from "./ClockRateLimitStore.js";
import type { DeviceCookies } from "./DeviceCookies.js";
import { HttpError } from "./errors.js";

export interface LoginRateLimitOptions {
  /** the wall clock (RealClock(1) in the product; a VirtualClock in tests) */
  clock: Clock;
  logger: Logger;
  /** failed logins allowed per username inside the window (default 5) */
  perUser?: number;
  /** failed logins allowed per client address inside the window (default 20) */
  perIp?: number;
  /** failed logins allowed per device cookie inside the window (default 10) */
  perDevice?: number;
  /** who a request's device cookie says logged in from this browser before */
  devices: DeviceCookies;
  windowMs?: number;
  /** windows each limiter keeps at most (default 10 000; see ClockRateLimitStore) */
  maxKeys?: number;
}

/** `alice` and `Alice` are one account (user names compare without case), so one counter. */
function userKey(req: Request): string {
  const name = (req.body as { username?: unknown } | undefined)?.username;
  return `user:${typeof name === "string" ? name.trim().toLowerCase().slice(0, 64) : ""}`;
}

/**
 * Login rate limiting (express-rate-limit), ahead of any password hashing (the cheapest checks first); only
 * failed attempts count (a 400 for a malformed body and a 503 from a full hashing queue checked no password
 * and do not count: a flood of junk bodies costs no hashing, so counted it would fill the username store,
 * which then holds every new name back). Past a limit an attempt gets 429 with Retry-After whether the
 * username exists or not and whether the password is right or not, so the answer tells an attacker nothing. Three counters (OWASP's authentication cheat
 * sheet, "Blocking Brute Force Attacks"):
 * - per client address, across usernames (one host trying many accounts);
 * - per username, across addresses (guessing one account from many hosts), but not for a browser with a
 *   device cookie of that user (DeviceCookies): the owner's known browser is never locked out by others'
 *   failures, while everyone else guessing that account is held back;
 * - per device cookie, so a known browser cannot guess without limit either.
 */
export function loginRateLimit(opts: LoginRateLimitOptions): RequestHandler[] {
  const windowMs = opts.windowMs ?? 15 * 60 * 1000;
  const trustedFor = (req: Request) => opts.devices.read(req);
  const make = (
    prefix: string,
    limit: number,
    key?: (req: Request) => string,
    skip?: (req: Request) => boolean,
    whenFull: WhenFull = "evict-oldest",
  ): RequestHandler => {
    const property = `loginLimit_${prefix}`;
    const store = new ClockRateLimitStore(opts.clock, windowMs, prefix, whenFull, opts.maxKeys);
    return rateLimit({
      windowMs,
      limit,
      store,
      requestPropertyName: property,
      skipSuccessfulRequests: true,
      requestWasSuccessful: (_req, res) => res.statusCode <= 400 || res.statusCode === 503,
      ...(skip ? { skip } : {}),
      standardHeaders: false, // the counts would tell a guesser how many tries are left
      legacyHeaders: false,
      // without keyGenerator: the client address, IPv6 grouped by /56 (the library's default)
      ...(key ? { keyGenerator: key } : {}),
      handler: (req, res, next) => {
        const key = (req as AugmentedRequest)[property]?.key ?? "";
        const seconds = Math.max(1, Math.ceil(store.msLeft(key) / 1000));
        res.set("Retry-After", String(seconds));
        opts.logger.warn({ ip: req.ip, limiter: prefix }, "login rate limit reached");
        next(new HttpError(429, `too many failed logins; retry in ${seconds} s`));
      },
      logger: {
        warn: (err, message) => opts.logger.warn({ err: String(err) }, message ?? "rate limiter"),
        error: (err, message) => opts.logger.error({ err: String(err) }, message ?? "rate limiter"),
      },
    });
  };
  return [
    make("ip", opts.perIp ?? 20),
    // Full of failing usernames (thousands of addresses at once), a new name is held back rather than an
    // account's count wiped; the owner's known browser skips this limiter. An address or device window
    // forgotten instead gives back 20 or 10 tries to whoever already holds thousands of addresses.
    make(
      "user",
      opts.perUser ?? 5,
      userKey,
      (req) => trustedFor(req)?.user === userKey(req).slice(5),
      "refuse-new",
    ),
    make(
      "device",
      opts.perDevice ?? 10,
      (req) => `device:${trustedFor(req)?.id ?? ""}`,
      (req) => trustedFor(req) === null,
    ),
  ];
}
