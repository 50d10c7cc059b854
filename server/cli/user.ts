/**
 * `npm run user -- add|passwd|remove|list [NAME] [--role admin|operator]`: the console's users, in
 * DATA_DIR/console.db (the same file the running server uses; changes apply at its next request). A
 * process entry like server/main.ts: it reads the environment (DATA_DIR). The password is typed at a
 * hidden prompt, or read from the first line of stdin when that is not a terminal; never from argv, where
 * the shell history and `ps` would keep it.
 */
import { parseArgs } from "node:util";
import { ROLE_NAMES, type RoleName } from "../../shared/api.js";
import { RealClock } from "../../shared/clock.js";
import { ConfigError, loadConfig } from "../config.js";
import { consoleDatabaseFile, openConsoleDatabase } from "../console/ConsoleDatabase.js";
import { SqliteSessionStore } from "../console/SqliteSessionStore.js";
import { UserError, UserStore } from "../console/UserStore.js";
import { runCli, UsageError } from "./cliArgs.js";

const USAGE = `usage: npm run user -- <command> [NAME] [--role admin|operator]

  add NAME [--role R]   add a user (role operator unless --role admin); asks for the password
  passwd NAME           set a new password; the user's sessions end
  remove NAME           remove a user; their sessions end
  list                  the users and their roles

The password is asked for (hidden), or read from the first line of stdin:
  printf '%s\\n' "$PASSWORD" | npm run user -- add alice
Users live in DATA_DIR/console.db (default ./data).
`;

const out = (s: string) => process.stdout.write(s);
const err = (s: string) => process.stderr.write(s);

/** Read one line from a terminal without echoing it. */
function promptHidden(question: string): Promise<string> {
  const stdin = process.stdin;
  return new Promise((resolve, reject) => {
    err(question);
    let typed = "";
    stdin.setRawMode(true);
    stdin.resume();
    stdin.setEncoding("utf8");
    const done = (fn: () => void) => {
      stdin.setRawMode(false);
      stdin.pause();
      stdin.removeListener("data", onData);
      err("\n");
      fn();
    };
    const onData = (chunk: string) => {
      for (const ch of chunk) {
        if (ch === "\r" || ch === "\n") return done(() => resolve(typed));
        if (ch === "\u0003") return done(() => reject(new UsageError("cancelled")));
        if (ch === "\u007f" || ch === "\b") typed = typed.slice(0, -1);
        else if (ch >= " ") typed += ch;
      }
    };
    stdin.on("data", onData);
  });
}

/** The first line of a piped stdin. */
async function readStdinLine(): Promise<string> {
  let text = "";
  for await (const chunk of process.stdin) {
    text += (chunk as Buffer).toString("utf8");
    if (text.includes("\n")) break;
  }
  return text.split(/\r?\n/)[0] ?? "";
}

async function askPassword(name: string): Promise<string> {
  let password: string;
  if (process.stdin.isTTY) {
    password = await promptHidden(`password for ${name}: `);
    const again = await promptHidden("again: ");
    if (again !== password) throw new UsageError("the two passwords differ");
  } else {
    password = await readStdinLine();
  }
  if (password.length < 8) throw new UsageError("the password must be at least 8 characters");
  if (password.length > 256) throw new UsageError("the password must be at most 256 characters");
  return password;
}

async function main(argv: string[]): Promise<number> {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv,
      options: { role: { type: "string" }, help: { type: "boolean", short: "h" } },
      allowPositionals: true,
      strict: true,
    });
  } catch (e) {
    const msg = (e as Error).message;
    const hint = /password/i.test(msg)
      ? "passwords are never taken from the command line: type it, or pipe it on stdin\n"
      : "";
    err(`user: ${msg}\n${hint}${USAGE}`);
    return 2;
  }
  const { values, positionals } = parsed;
  if (values.help) {
    out(USAGE);
    return 0;
  }
  const [command, name, ...rest] = positionals;
  if (!command || rest.length > 0) {
    err(USAGE);
    return 2;
  }
  let config;
  try {
    config = loadConfig(process.env);
  } catch (e) {
    if (e instanceof ConfigError) {
      err(`user: bad configuration: ${e.message}\n`);
      return 2;
    }
    throw e;
  }
  const clock = new RealClock(1);
  const db = openConsoleDatabase(consoleDatabaseFile(config.dataDir));
  try {
    const users = new UserStore(db, () => clock.now());
    // Sessions of a removed user, or of an old password, end now; the server closes their MQTT links.
    const sessions = new SqliteSessionStore(db, clock, 0);
    const needName = () => {
      if (!name) throw new UsageError(`${command} needs a NAME`);
      return name;
    };
    switch (command) {
      case "add": {
        const user = needName();
        const role = (values.role ?? "operator") as RoleName;
        if (!ROLE_NAMES.includes(role))
          throw new UsageError(`--role must be one of ${ROLE_NAMES.join(", ")}`);
        if (users.find(user)) throw new UserError(`user ${user} already exists`, "exists");
        await users.add(user, await askPassword(user), role);
        out(`added ${user} (${role})\n`);
        return 0;
      }
      case "passwd": {
        const user = needName();
        if (!users.find(user)) throw new UserError(`no user ${user}`, "unknown");
        await users.setPassword(user, await askPassword(user));
        const ended = sessions.endSessionsOf(user).length;
        out(`password of ${user} changed${ended ? `; ${ended} session(s) ended` : ""}\n`);
        return 0;
      }
      case "remove": {
        const user = needName();
        users.remove(user);
        const ended = sessions.endSessionsOf(user).length;
        out(`removed ${user}${ended ? `; ${ended} session(s) ended` : ""}\n`);
        return 0;
      }
      case "list": {
        if (name) throw new UsageError("list takes no NAME");
        const list = users.list();
        const width = Math.max(4, ...list.map((u) => u.name.length));
        out(`${"name".padEnd(width)}  role      created\n`);
        for (const u of list)
          out(`${u.name.padEnd(width)}  ${u.role.padEnd(8)}  ${new Date(u.createdAt).toISOString()}\n`);
        return 0;
      }
      default:
        throw new UsageError(`unknown command ${command}`);
    }
  } catch (e) {
    if (e instanceof UsageError) {
      err(`user: ${e.message}\n`);
      return 2;
    }
    if (e instanceof UserError) {
      err(`user: ${e.message}\n`);
      return 1;
    }
    throw e;
  } finally {
    db.close();
  }
}

runCli("user", () => main(process.argv.slice(2)));
