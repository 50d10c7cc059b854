import type { APIRequestContext, Locator, Page } from "@playwright/test";
import { ADMIN, expect, FAST, test } from "./fixtures.js";
import { cleanToDone, logIn } from "./helpers.js";

// A system of its own: it adds a room, switches the robot to it and cleans there to done, twice.
// SIM_SPEED 16: the two runs to done take seconds.
test.use({
  systemLabel: "room-editor",
  systemConfig: FAST,
  viewport: { width: 1280, height: 900 },
});

const OPERATOR = { username: "olga", password: "olga-password-1" };

/** the top view's item for `ref` (the model's ItemRef, as the view writes it) */
const item = (page: Page, ref: object) => page.locator(`#room-editor [data-ref='${JSON.stringify(ref)}']`);

/** Drag `what` by its middle onto the middle of tile (col, row) of the top view, as a person would. */
async function dragToTile(page: Page, what: Locator, col: number, row: number): Promise<void> {
  const floor = await page.locator("#room-editor .top-view .floor").boundingBox();
  const box = await what.boundingBox();
  if (!floor || !box) throw new Error("the top view is not drawn");
  const cols = 6; // the room this test builds
  const tile = floor.width / cols;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  // in steps, so the drag passes over other tiles like a hand's would
  await page.mouse.move(floor.x + (col + 0.5) * tile, floor.y + (row + 0.5) * tile, { steps: 8 });
  await page.mouse.up();
}

/** A REST call with the page's session and CSRF token: what a script of this user could do. */
async function call(api: APIRequestContext, method: string, url: string, body?: unknown): Promise<number> {
  const session = (await (await api.get("/api/session")).json()) as { csrfToken: string };
  const res = await api.fetch(url, { method, headers: { "X-CSRF-Token": session.csrfToken }, data: body });
  return res.status();
}

test("an admin builds a 6×6 room in the editor, switches the robot to it, cleans, carries it back, cleans again", async ({
  page,
  simTime,
}) => {
  test.setTimeout(300_000);
  await logIn(page);
  await page.getByRole("link", { name: "Rooms" }).click();
  await expect(page).toHaveURL(/\/rooms$/);
  await expect(page.locator('#rooms-list li[data-room="empty-8x8"]')).toContainText("built-in");

  await page.getByRole("button", { name: "New room" }).click();
  await page.getByLabel("Room name").fill("e2e-six");
  await page.getByLabel("Room name").press("Enter");
  await expect(page.locator("#editor-cols")).toHaveValue("6");
  await expect(page.locator("#editor-rows")).toHaveValue("6");

  // one piece of furniture, dragged into place
  await page.getByRole("button", { name: "Add furniture" }).click();
  const furniture = item(page, { kind: "static", index: 0 });
  await dragToTile(page, furniture, 3, 1);
  await expect(page.locator("#prop-x")).toHaveValue("3");
  await expect(page.locator("#prop-y")).toHaveValue("1");
  await page.locator("#prop-name").fill("table");
  await page.locator("#prop-name").press("Enter");
  await expect(furniture).toHaveAttribute("aria-label", "furniture table, at 3, 1, 1 × 1");

  // a moving obstacle with two waypoints: its second one dragged down the room
  await page.getByRole("button", { name: "Add moving obstacle" }).click();
  await dragToTile(page, item(page, { kind: "waypoint", index: 0, point: 1 }), 4, 4);
  await expect(page.locator("#editor-props .waypoints li")).toHaveCount(2);
  await expect(page.locator("#prop-wp1-y")).toHaveValue("4");
  await expect(page.locator("#room-editor .top-view .path")).toHaveAttribute(
    "points",
    /^4\.5,0\.5 4\.4,4\.4$/,
  );

  // validation as you edit, in the server's words: the table on the start tile, then undone
  await dragToTile(page, furniture, 0, 0);
  await expect(page.locator("#editor-problem")).toHaveText(
    "Cannot be saved: staticObstacles[0]: must not cover the robot's starting tile",
  );
  await expect(page.getByRole("button", { name: "Save as new room" })).toBeDisabled();
  await page.keyboard.press("Control+z");
  await expect(page.locator("#editor-problem")).toHaveText("This room can be saved.");
  await expect(furniture).toHaveAttribute("aria-label", /at 3, 1,/);

  await page.getByRole("button", { name: "Save as new room" }).click();
  await expect(page.locator("#editor-message")).toHaveText("Saved as e2e-six.");
  await page.getByRole("button", { name: "Use for ddr" }).click();
  await expect(page.locator("#editor-message")).toHaveText("ddr now runs e2e-six.");

  await page.getByRole("link", { name: "Dashboard" }).click();
  await expect(page.locator("#event-log")).toContainText("switched to room e2e-six by admin");
  await cleanToDone(page, simTime);

  // carry it back with the dashboard's button, clean again
  const carry = page.getByRole("button", { name: "Carry the robot back" });
  await expect(carry).toBeEnabled();
  await carry.click();
  await expect(page.locator("#phase")).toHaveText("idle");
  await cleanToDone(page, simTime);

  // the robot ran the new room: it is its room in the library
  await page.getByRole("link", { name: "Rooms" }).click();
  await expect(page.locator('#rooms-list li[data-room="e2e-six"]')).toContainText("runs on ddr");
  // two runs, both done, no restart
  const history = (await (await page.request.get("/api/history")).json()) as { runs: { outcome: string }[] };
  expect(history.runs.map((r) => r.outcome)).toEqual(["done", "done"]);
});

test("an operator sees no Rooms page and cannot reach the room routes", async ({ page, request }) => {
  // the admin adds the operator through the API (no second page to draw)
  expect(
    (
      await request.post("/api/login", { data: { username: ADMIN.username, password: ADMIN.password } })
    ).status(),
  ).toBe(200);
  const added = await call(request, "POST", "/api/users", {
    name: OPERATOR.username,
    password: OPERATOR.password,
    role: "operator",
  });
  expect(added).toBe(201);
  await logIn(page, OPERATOR);
  await expect(page.getByRole("link", { name: "Rooms" })).toBeHidden();
  await page.goto("/rooms");
  await expect(page.locator("#dashboard")).toBeVisible();
  await expect(page.locator("#rooms-view")).toBeHidden();
  await expect(page).toHaveURL(/\/$/);
  const six = { name: "olgas", room: { cols: 6, rows: 6 }, robot: { col: 0, row: 0, facing: "s" } };
  expect(await call(page.request, "POST", "/api/rooms", six)).toBe(403);
  expect(await call(page.request, "PUT", "/api/robots/ddr/room", { room: "empty-8x8" })).toBe(403);
  expect(await call(page.request, "DELETE", "/api/maps/empty-8x8")).toBe(403);
});
