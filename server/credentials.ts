import { randomBytes } from "node:crypto";
import { promises as fs } from "node:fs";
import path from "node:path";
import { z } from "zod";
import { writeFileAtomic } from "./atomicWrite.js";
import { SERVICE_ROLES, type ServiceRole } from "./broker/serviceAccounts.js";

const AccountSchema = z.object({ username: z.string().min(1), password: z.string().min(16) });
type Account = z.infer<typeof AccountSchema>;

const SecretsFileSchema = z.object({
  sessionSecret: z.string().min(32),
  mqtt: AccountSchema,
  /** one account per role (absent in files written before per-role accounts: filled in and saved) */
  services: z.partialRecord(z.enum(SERVICE_ROLES), AccountSchema).optional(),
});

export interface Secrets {
  /** signs the console's session cookies */
  sessionSecret: string;
  /**
   * The robot's account, under the name the first secrets files gave the one services' account (tools such
   * as `npm run robot:emulate` read it). The same as `services.robot`.
   */
  mqtt: Account;
  /** the embedded broker's account of each role (server/broker/serviceAccounts.ts says what each may publish) */
  services: Record<ServiceRole, Account>;
}

const newAccount = (role: ServiceRole): Account => ({
  username: `ddr-${role}`,
  password: randomBytes(24).toString("base64url"),
});

/**
 * Secrets generated at first start and kept in DATA_DIR/secrets.json (mode 0600), never in the code: the
 * session-cookie secret and the services' MQTT accounts on the embedded broker, one per role. A file from
 * before per-role accounts keeps its secret and its account (which becomes the robot's) and gets the rest.
 */
export async function loadOrCreateSecrets(dataDir: string): Promise<Secrets> {
  const file = path.join(dataDir, "secrets.json");
  let stored: z.infer<typeof SecretsFileSchema> | null = null;
  try {
    const parsed = SecretsFileSchema.safeParse(JSON.parse(await fs.readFile(file, "utf8")));
    if (!parsed.success)
      throw new Error(`${file} is not a valid secrets file; delete it to generate new secrets`);
    stored = parsed.data;
  } catch (err) {
    if ((err as NodeJS.ErrnoException).code !== "ENOENT") throw err;
  }
  const robot = stored?.mqtt ?? stored?.services?.robot ?? newAccount("robot");
  const services = {} as Record<ServiceRole, Account>;
  for (const role of SERVICE_ROLES)
    services[role] = role === "robot" ? robot : (stored?.services?.[role] ?? newAccount(role));
  const secrets: Secrets = {
    sessionSecret: stored?.sessionSecret ?? randomBytes(32).toString("base64url"),
    mqtt: robot,
    services,
  };
  const complete = stored && SERVICE_ROLES.every((role) => stored.services?.[role]);
  if (!complete) await writeFileAtomic(file, JSON.stringify(secrets, null, 2), 0o600);
  return secrets;
}
