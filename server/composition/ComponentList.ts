import type { Role } from "../config.js";
import type { Component } from "./Component.js";
import type { FleetRobot, SystemContext } from "./SystemContext.js";

/**
 * One line of the system's list (server/system.ts): a component of the house, built once, or one of each
 * robot of ROBOTS; it runs when ROLES has `role` and `make` does not return null.
 */
export type ComponentLine =
  | { readonly role: Role; readonly make: (ctx: SystemContext) => Component | null }
  | {
      readonly role: Role;
      readonly perRobot: true;
      readonly make: (ctx: SystemContext, robot: FleetRobot) => Component | null;
    };

/** a component the house runs once */
export function house(role: Role, make: (ctx: SystemContext) => Component | null): ComponentLine {
  return { role, make };
}

/** a component every robot has its own of */
export function perRobot(
  role: Role,
  make: (ctx: SystemContext, robot: FleetRobot) => Component | null,
): ComponentLine {
  return { role, perRobot: true, make };
}

/**
 * The components of `lines` that run in ctx.config, built (not started), in the lines' order; with
 * `robot`, only that robot's (to add a robot at run time, or rebuild one's after its room changed).
 */
export function buildComponents(
  lines: readonly ComponentLine[],
  ctx: SystemContext,
  robot?: FleetRobot,
): Component[] {
  const built = lines
    .filter((line) => ctx.config.roles.includes(line.role))
    .flatMap((line) => {
      if (!("perRobot" in line)) return robot ? [] : [line.make(ctx)];
      return (robot ? [robot] : ctx.fleet).map((r) => line.make(ctx, r));
    });
  return built.filter((c): c is Component => c !== null);
}
