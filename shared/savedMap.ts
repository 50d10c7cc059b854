import { z } from "zod";
import { ROOM_ID_RE } from "./scene.js";

/** maps/{room}.json (ARCHITECTURE §5): obstacles only, `x`, everything else `0`. */
export const SavedMapSchema = z
  .object({
    room: z.string().regex(ROOM_ID_RE),
    cols: z.number().int().min(1),
    rows: z.number().int().min(1),
    cells: z.array(z.string().regex(/^[0x]+$/, "must hold only 0 and x")),
  })
  .strict()
  .superRefine((m, ctx) => {
    if (m.cells.length !== m.rows)
      ctx.addIssue({ code: "custom", path: ["cells"], message: `must have ${m.rows} rows` });
    m.cells.forEach((row, i) => {
      if (row.length !== m.cols)
        ctx.addIssue({ code: "custom", path: ["cells", i], message: `must have ${m.cols} columns` });
    });
  });
export type SavedMap = z.infer<typeof SavedMapSchema>;
