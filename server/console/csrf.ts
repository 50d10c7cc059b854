import { randomBytes, timingSafeEqual } from "node:crypto";
import type { Request, RequestHandler } from "express";
import type {} from "express-session";
import { HttpError } from "./errors.js";

declare module "express-session" {
  interface SessionData {
    csrfToken?: string;
  }
}

const SAFE_METHODS = new Set(["GET", "HEAD", "OPTIONS"]);

/** A fresh synchroniser token, kept in the session (OWASP CSRF cheat sheet: synchronizer token pattern). */
export function issueCsrfToken(req: Request): string {
  const token = randomBytes(32).toString("base64url");
  req.session.csrfToken = token;
  return token;
}

/**
 * A state-changing request whose browser says where it comes from (Origin; Sec-Fetch-Site in current
 * browsers) must come from this very origin. Checked before the session and the CSRF token, also at login.
 */
export const sameOrigin: RequestHandler = (req, _res, next) => {
  if (SAFE_METHODS.has(req.method)) return next();
  const origin = req.get("origin");
  if (origin !== undefined && origin !== `${req.protocol}://${req.get("host") ?? ""}`)
    return next(new HttpError(403, `cross-origin request from ${origin.slice(0, 100)} refused`));
  const site = req.get("sec-fetch-site");
  if (site !== undefined && site !== "same-origin" && site !== "none")
    return next(new HttpError(403, `a ${site} request refused`));
  next();
};

/** State-changing requests must carry the session's token in `X-CSRF-Token`. */
export function csrfProtection(): RequestHandler {
  return (req, _res, next) => {
    if (SAFE_METHODS.has(req.method)) return next();
    const expected = req.session?.csrfToken;
    const given = req.get("x-csrf-token");
    if (!expected || !given || !sameToken(expected, given))
      return next(new HttpError(403, "missing or wrong CSRF token (header X-CSRF-Token)"));
    next();
  };
}

function sameToken(a: string, b: string): boolean {
  const x = Buffer.from(a);
  const y = Buffer.from(b);
  return x.length === y.length && timingSafeEqual(x, y);
}
