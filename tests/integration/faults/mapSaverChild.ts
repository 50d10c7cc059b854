/**
 * The child process of map-save-kill.test.ts: once loaded it prints `ready` and waits for `go N` on stdin
 * (N: the generation on disk), then saves ever newer maps of one room with the product's MapStore as fast as
 * it can, until it is killed, printing `saving N` before each save begins and `saved N` after it has resolved
 * (synchronously, so each line is out before the next step). Waiting for `go` lets the test load the next child while this one runs.
 * argv: dir room cols rows
 */
import { writeSync } from "node:fs";
import { MapStore } from "../../../server/cleaner/MapStore.js";
import { silentLogger } from "../../../shared/logger.js";
import { generationMap } from "./generationMap.js";

const [dir, room, cols, rows] = process.argv.slice(2);
if (!dir || !room || !cols || !rows) throw new Error("usage: dir room cols rows");
const store = new MapStore(dir, silentLogger);
writeSync(1, "ready\n");
let gen = await new Promise<number>((resolve) => {
  let input = "";
  process.stdin.on("data", (chunk: Buffer) => {
    input += chunk.toString();
    const m = /^go (\d+)\n/.exec(input);
    if (m) resolve(Number(m[1]));
  });
});
for (;;) {
  gen++;
  writeSync(1, `saving ${gen}\n`);
  await store.save(generationMap(room, Number(cols), Number(rows), gen));
  writeSync(1, `saved ${gen}\n`);
}
