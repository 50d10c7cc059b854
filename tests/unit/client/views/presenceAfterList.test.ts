import { describe, expect, it } from "vitest";
import { presenceAfterList } from "../../../../client/src/views/presenceAfterList.js";

describe("presenceAfterList", () => {
  it("keeps what the live link said over the list's answer, which may be older (a last will came first)", () => {
    const listed = { cleaner: { online: true, at: 5 }, robot: { online: true, at: 5 } };
    const heard = { cleaner: { online: false, at: 0 } };
    expect(presenceAfterList(listed, heard)).toEqual({
      cleaner: { online: false, at: 0 },
      robot: { online: true, at: 5 },
    });
  });

  it("takes the list's answer for every component the live link has not spoken of", () => {
    const listed = { cleaner: { online: true, at: 5 }, sim: { online: false, at: 3 } };
    expect(presenceAfterList(listed, undefined)).toEqual(listed);
    expect(presenceAfterList({}, { blinker: { online: true, at: 1 } })).toEqual({
      blinker: { online: true, at: 1 },
    });
  });
});
