import { randomBytes } from "node:crypto";
import { promises as fs } from "node:fs";
import path from "node:path";
import { z } from "zod";
import { writeFileAtomic } from "./atomicWrite.js";

const SecretsSchema = z.object({
  sessionSecret: z.string().min(32),
  mqtt: z.object({ username: z.string().min(1), password: z.string().min(16) }),
});
export type Secrets = z.infer<typeof SecretsSchema>;

/**
 * Secrets generated at first start and kept in DATA_DIR/secrets.json (mode 0600), never in the code: the
 * session-cookie secret and the services' MQTT account on the embedded broker.
 */
export async function loadOrCreateSecrets(dataDir: string): Promise<Secrets> {
  const file = path.join(dataDir, "secrets.json");
  try {
    const parsed = SecretsSchema.safeParse(JSON.parse(await fs.readFile(file, "utf8")));
    if (parsed.success) return parsed.data;
    throw new Error(`${file} is not a valid secrets file; delete it to generate new secrets`);
  } catch (err) {
    if ((err as NodeJS.ErrnoException).code !== "ENOENT") throw err;
  }
  const secrets: Secrets = {
    sessionSecret: randomBytes(32).toString("base64url"),
    mqtt: { username: "ddr-service", password: randomBytes(24).toString("base64url") },
  };
  await writeFileAtomic(file, JSON.stringify(secrets, null, 2), 0o600);
  return secrets;
}
