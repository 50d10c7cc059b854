import type { IncomingMessage, ServerResponse } from "node:http";
import type { RequestHandler } from "express";
import helmet from "helmet";

/** A Host header fit to go into a CSP source (anything else falls back to 'self' alone). */
const HOST_RE = /^(?:[A-Za-z0-9.-]+|\[[0-9A-Fa-f:.]+\])(?::\d{1,5})?$/;

function liveSource(scheme: "ws" | "wss") {
  return (req: IncomingMessage, _res: ServerResponse): string => {
    const host = req.headers.host ?? "";
    return HOST_RE.test(host) ? `${scheme}://${host}` : "'self'";
  };
}

function policy(secure: boolean): RequestHandler {
  return helmet({
    contentSecurityPolicy: {
      useDefaults: false,
      directives: {
        defaultSrc: ["'self'"],
        // the built client only: no inline script, no eval
        scriptSrc: ["'self'"],
        scriptSrcAttr: ["'none'"],
        styleSrc: ["'self'"],
        imgSrc: ["'self'", "data:"],
        fontSrc: ["'self'"],
        // the REST API and MQTT over WebSocket at /mqtt, on this very host
        connectSrc: ["'self'", liveSource(secure ? "wss" : "ws")],
        // mqtt.js keeps its keepalive timer in a blob: worker, which background tabs do not throttle
        workerSrc: ["'self'", "blob:"],
        objectSrc: ["'none'"],
        baseUri: ["'self'"],
        formAction: ["'self'"],
        frameAncestors: ["'none'"],
        // only where the page came over TLS: on plain HTTP it would break every request
        ...(secure ? { upgradeInsecureRequests: [] } : {}),
      },
    },
    strictTransportSecurity: secure ? { maxAge: 180 * 24 * 3600 } : false,
    referrerPolicy: { policy: "same-origin" },
  });
}

/**
 * helmet's headers with the console's Content-Security-Policy: its own scripts, styles and images, and
 * connections to itself and its own ws:// (or wss://) endpoint. upgrade-insecure-requests and HSTS only
 * behind TLS (`req.secure`, which TRUST_PROXY lets a local reverse proxy set).
 */
export function securityHeaders(): RequestHandler {
  const plain = policy(false);
  const tls = policy(true);
  return (req, res, next) => (req.secure ? tls : plain)(req, res, next);
}

/** The CSP of the one server-rendered page (/api/docs): no script at all, its stylesheet by hash. */
export function docsPagePolicy(styleHash: string): string {
  return [
    "default-src 'none'",
    `style-src '${styleHash}'`,
    "img-src 'self' data:",
    "base-uri 'none'",
    "form-action 'none'",
    "frame-ancestors 'none'",
  ].join("; ");
}
