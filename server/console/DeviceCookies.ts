import { createHmac, randomBytes, timingSafeEqual } from "node:crypto";
import type { Request, Response } from "express";

export const DEVICE_COOKIE = "ddr.dev";
const MAX_AGE_MS = 365 * 24 * 60 * 60 * 1000;

/**
 * Device cookies (OWASP, "Slow Down Online Guessing Attacks with Device Cookies"): a browser that logged in
 * as a user gets a signed, long-lived cookie naming that user. A login for that user from that browser is
 * not held back by the account's lockout, which only slows the guessing from everywhere else; so an
 * attacker hammering the admin account from many addresses neither guesses the password nor locks the
 * owner out. A device's own failures are limited by its cookie id (loginRateLimit).
 */
export class DeviceCookies {
  constructor(private readonly secret: string) {}

  /** Give the browser a device cookie for `user` (after a successful login). */
  issue(req: Request, res: Response, user: string): void {
    const body = `${Buffer.from(user.toLowerCase()).toString("base64url")}.${randomBytes(12).toString("base64url")}`;
    res.cookie(DEVICE_COOKIE, `${body}.${this.sign(body)}`, {
      httpOnly: true,
      sameSite: "strict",
      secure: req.secure, // behind TLS (TRUST_PROXY), as the session cookie
      maxAge: MAX_AGE_MS,
      path: "/api/login",
    });
  }

  /** The valid device cookie of the request, if any: whose it is (lowercase) and its id. */
  read(req: Request): { user: string; id: string } | null {
    const raw = cookieValue(req.headers.cookie, DEVICE_COOKIE);
    const parts = raw?.split(".");
    if (parts?.length !== 3) return null;
    const [user, nonce, mac] = parts as [string, string, string];
    const expected = Buffer.from(this.sign(`${user}.${nonce}`));
    const given = Buffer.from(mac);
    if (expected.length !== given.length || !timingSafeEqual(expected, given)) return null;
    return { user: Buffer.from(user, "base64url").toString("utf8"), id: nonce };
  }

  private sign(body: string): string {
    return createHmac("sha256", this.secret).update(`device-cookie:${body}`).digest("base64url");
  }
}

function cookieValue(header: string | undefined, name: string): string | undefined {
  for (const part of (header ?? "").split(";")) {
    const eq = part.indexOf("=");
    if (eq > 0 && part.slice(0, eq).trim() === name) return decodeURIComponent(part.slice(eq + 1).trim());
  }
  return undefined;
}
