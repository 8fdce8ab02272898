import { readFileSync } from "node:fs";
import { cylinderMesh, LatticeAnimation, parseSceneOfKind } from "@animlab/core";
import type { Page } from "@playwright/test";
import { controlPoint, openFfdExample } from "./ffdHelpers.js";
import { expect, test } from "./fixtures.js";

// The tooltip beside the pointer in the FFD view: the hovered vertex's (s, t, u), the numbers
// of core's binding (computed here in Node from the same scene and mesh), within 40 px of the
// pointer; over a control point, the point's name.

const ROD = JSON.parse(
  readFileSync(new URL("../../../examples/ffd-twisting-rod.json", import.meta.url), "utf8"),
);

/** Core's (s, t, u) of every vertex of the twisting rod: its cylinder as the studio builds it (src/ffd/ffdMeshes.ts). */
function rodLocal(): Float64Array {
  const scene = parseSceneOfKind(ROD, "ffd");
  if (scene.mesh.type !== "builtin") throw new Error("the rod's mesh is built in");
  const { resolution } = scene.mesh;
  const mesh = cylinderMesh(0.5, 4, resolution, resolution);
  const animation = new LatticeAnimation(scene, mesh.positions);
  return Float64Array.from(animation.ffd.bind(mesh.positions).local);
}

/** The distance (px) from point (x, y) to the nearest point of `box`. */
function distanceToBox(x: number, y: number, box: { x: number; y: number; width: number; height: number }) {
  const dx = Math.max(box.x - x, 0, x - (box.x + box.width));
  const dy = Math.max(box.y - y, 0, y - (box.y + box.height));
  return Math.hypot(dx, dy);
}

/** "−0.250" (the studio's true minus sign) → -0.25. */
const parseNumber = (text: string) => Number(text.replace("\u2212", "-"));

async function pointedVertex(page: Page): Promise<{ vertex: number; screen: [number, number] } | null> {
  const text = await page.getByTestId("ffd-canvas").getAttribute("data-pointed-vertex");
  return text ? JSON.parse(text) : null;
}

test("hovering the mesh shows the vertex's (s, t, u) from core's binding beside the pointer", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const local = rodLocal();
  const canvas = page.getByTestId("ffd-canvas");
  const tooltip = page.getByTestId("ffd-tooltip");
  await expect(tooltip).toBeHidden();
  const box = (await canvas.boundingBox())!;
  // Three places on the rod (left of its axis, where no control point is drawn over it), and
  // one near the view's right edge, where the tooltip turns to the pointer's left.
  const between = async (a: number, b: number, f: number): Promise<[number, number]> => {
    const [ax, ay] = await controlPoint(page, a);
    const [bx, by] = await controlPoint(page, b);
    return [ax + f * (bx - ax), ay + f * (by - ay)];
  };
  // Along the rod between P(1, 1, 0) and P(1, 3, 0) (flat indices 4 and 10), a little inside.
  const places = [await between(4, 10, 0.3), await between(4, 10, 0.55), await between(4, 10, 0.8)];
  let checked = 0;
  for (const [x0, y0] of places) {
    const [x, y] = [x0 + 12, y0];
    await page.mouse.move(x, y);
    await expect(tooltip).toBeVisible();
    const title = (await page.getByTestId("ffd-tooltip-title").textContent()) ?? "";
    if (!title.startsWith("vertex")) continue; // a control point is drawn there
    const vertex = Number(/^vertex (\d+)$/.exec(title)![1]);
    // The vertex is the one under the pointer (a corner of the triangle hit, a few px away).
    await expect.poll(async () => (await pointedVertex(page))?.vertex).toBe(vertex);
    const pointed = (await pointedVertex(page))!;
    expect(Math.hypot(box.x + pointed.screen[0] - x, box.y + pointed.screen[1] - y)).toBeLessThan(12);
    // Within 40 px of the pointer, and not over it.
    const tip = (await tooltip.boundingBox())!;
    expect(distanceToBox(x, y, tip)).toBeLessThanOrEqual(40);
    expect(distanceToBox(x, y, tip)).toBeGreaterThan(0);
    // Its (s, t, u) are core's, to the three decimals shown.
    const body = (await page.getByTestId("ffd-tooltip-body").textContent()) ?? "";
    const match = /^\(s, t, u\) = \(([^,]+), ([^,]+), ([^)]+)\)$/.exec(body);
    expect(match, body).not.toBeNull();
    const shown = match!.slice(1).map(parseNumber);
    for (let axis = 0; axis < 3; axis++)
      expect(Math.abs(shown[axis]! - local[3 * vertex + axis]!)).toBeLessThanOrEqual(0.0005 + 1e-12);
    // The Explain panel explains the same vertex, with more digits.
    await expect(page.getByTestId("ffd-vertex")).toHaveText(`vertex ${vertex}`);
    checked++;
  }
  expect(checked).toBeGreaterThanOrEqual(2);

  // Off the mesh: no tooltip.
  await page.mouse.move(box.x + 10, box.y + box.height - 10);
  await expect(tooltip).toBeHidden();
  await expect(canvas).not.toHaveAttribute("data-pointed-vertex", /.*/);
});

test("over a control point the tooltip names it; near the view's edge it turns inward", async ({
  studio: page,
}) => {
  await openFfdExample(page, "ffd-twisting-rod");
  const canvas = page.getByTestId("ffd-canvas");
  const tooltip = page.getByTestId("ffd-tooltip");
  const inView = async () => {
    const view = (await page.getByTestId("ffd-view").boundingBox())!;
    const tip = (await tooltip.boundingBox())!;
    return (
      tip.x >= view.x &&
      tip.y >= view.y &&
      tip.x + tip.width <= view.x + view.width &&
      tip.y + tip.height <= view.y + view.height
    );
  };

  // P(2, 0, 2) (flat index (2 * 5 + 0) * 3 + 2 = 32): a corner of the lattice's bottom.
  const [x, y] = await controlPoint(page, 32);
  await page.mouse.move(x, y);
  await expect(canvas).toHaveAttribute("data-hovered-point", "32");
  await expect(page.getByTestId("ffd-tooltip-title")).toHaveText("P202");
  await expect(page.getByTestId("ffd-tooltip-body")).toHaveText("click to select (Shift: add)");
  expect(distanceToBox(x, y, (await tooltip.boundingBox())!)).toBeLessThanOrEqual(40);
  expect(await inView()).toBe(true);
  await page.mouse.click(x, y);
  await expect(page.getByTestId("ffd-selection")).toHaveText("Selected: P202");
  // On the gizmo's handles (drawn over the point it moves) the tooltip keeps out of the way.
  await page.mouse.move(x + 1, y);
  await expect(tooltip).toBeHidden();
  // Shift+click P(0, 0, 0) too: the gizmo goes there, and P202 says it is selected.
  const [ox, oy] = await controlPoint(page, 0);
  await page.keyboard.down("Shift");
  await page.mouse.click(ox, oy);
  await page.keyboard.up("Shift");
  await expect(page.getByTestId("ffd-selection")).toHaveText("Selected: P202, P000");
  await page.mouse.move(x, y);
  await expect(page.getByTestId("ffd-tooltip-title")).toHaveText("P202");
  await expect(page.getByTestId("ffd-tooltip-body")).toHaveText("selected · the arrows move it");
  await expect(tooltip).toBeVisible();

  // Zoomed in until the rod fills the view: at its right edge the tooltip is left of the
  // pointer, at its bottom edge above it, inside the view and within 40 px of the pointer.
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let step = 0; step < 40; step++) await page.mouse.wheel(0, -100);
  for (const [px, py, side] of [
    [box.x + box.width - 30, box.y + box.height / 2, "left"],
    [box.x + box.width / 2 - 30, box.y + box.height - 30, "above"],
  ] as const) {
    await expect
      .poll(async () => {
        await page.mouse.move(px, py);
        return tooltip.isVisible();
      })
      .toBe(true);
    const tip = (await tooltip.boundingBox())!;
    expect(distanceToBox(px, py, tip)).toBeLessThanOrEqual(40);
    expect(await inView()).toBe(true);
    if (side === "left") expect(tip.x + tip.width).toBeLessThan(px);
    else expect(tip.y + tip.height).toBeLessThan(py);
  }
});
