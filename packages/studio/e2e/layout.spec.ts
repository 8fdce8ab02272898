import type { Page } from "@playwright/test";
import { expect, test } from "./fixtures.js";

/**
 * The studio at a phone's, a tablet's and a laptop's size, in every lab: nothing scrolls
 * sideways, every control can be reached and is not covered, no label is clipped, the canvas
 * keeps its share of the width, and the four labs' panel sections look the same.
 */

const SIZES = [
  { name: "phone", width: 390, height: 844, canvasShare: 0.95 },
  { name: "tablet", width: 1024, height: 768, canvasShare: 0.6 },
  { name: "laptop", width: 1440, height: 900, canvasShare: 0.55 },
] as const;

const LABS = ["path", "motion", "morph", "ffd"] as const;

interface ControlProblem {
  control: string;
  problem: string;
}

/**
 * In the page: every visible interactive control (buttons, inputs, selects, tabs, section
 * titles) is scrolled to the middle of the screen, then `elementFromPoint` at its centre must be
 * the control itself or inside it; every label, button, tab and heading must show all its text
 * (scrollWidth ≤ clientWidth).
 */
async function controlProblems(page: Page, scope: string): Promise<ControlProblem[]> {
  return page.evaluate((scopeSelector) => {
    const problems: { control: string; problem: string }[] = [];
    const root = document.querySelector(scopeSelector) ?? document.body;
    const describe = (node: Element) => {
      const id = node.getAttribute("data-testid") ?? node.id;
      const text = (node.textContent ?? "").trim().slice(0, 40);
      return `${node.tagName.toLowerCase()}${id ? `[${id}]` : ""} "${text}"`;
    };
    const shown = (node: Element) => {
      const style = getComputedStyle(node);
      if (style.visibility === "hidden" || style.display === "none") return false;
      const box = node.getBoundingClientRect();
      if (box.width < 2 || box.height < 2) return false; // visually hidden (file inputs)
      return node.closest("[hidden], details:not([open]) > :not(summary)") === null;
    };
    const controls = root.querySelectorAll<HTMLElement>(
      'button, input, select, textarea, summary, [role="tab"], a[href]',
    );
    for (const control of controls) {
      if (!shown(control)) continue;
      control.scrollIntoView({ block: "center", inline: "center", behavior: "instant" });
      const box = control.getBoundingClientRect();
      const x = box.left + box.width / 2;
      const y = box.top + box.height / 2;
      if (x < 0 || y < 0 || x > innerWidth || y > innerHeight) {
        problems.push({ control: describe(control), problem: `centre (${x}, ${y}) off screen` });
        continue;
      }
      const hit = document.elementFromPoint(x, y);
      if (!hit || !(hit === control || control.contains(hit))) {
        problems.push({
          control: describe(control),
          problem: `covered by ${hit ? describe(hit) : "nothing"}`,
        });
      }
    }
    const texts = root.querySelectorAll<HTMLElement>(
      'label, button, [role="tab"], summary, h2, h3, .hint, .field > label',
    );
    for (const text of texts) {
      if (!shown(text)) continue;
      if (text.scrollWidth > text.clientWidth + 1) {
        problems.push({
          control: describe(text),
          problem: `text clipped: scrollWidth ${text.scrollWidth} > clientWidth ${text.clientWidth}`,
        });
      }
    }
    window.scrollTo(0, 0);
    return problems;
  }, scope);
}

async function openLab(page: Page, lab: (typeof LABS)[number]): Promise<void> {
  await page.getByTestId(`lab-${lab}`).click();
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", lab);
  if (lab === "ffd") await expect(page.getByTestId("ffd-view-host").locator("canvas")).toBeVisible();
}

for (const size of SIZES) {
  test.describe(`at ${size.width}×${size.height} (${size.name})`, () => {
    test.use({ viewport: { width: size.width, height: size.height } });

    for (const lab of LABS) {
      test(`the ${lab} lab fits: no sideways scroll, every control reachable, nothing clipped`, async ({
        studio: page,
      }) => {
        await openLab(page, lab);
        const wide = size.width >= 1280;
        const report: ControlProblem[] = [];

        // The page never scrolls sideways.
        const overflow = await page.evaluate(() => document.documentElement.scrollWidth - innerWidth);
        expect(overflow, "horizontal overflow of the page (px)").toBeLessThanOrEqual(0);

        // The canvas is the hero: its share of the window's width.
        const host = page.locator(".lab-stage .view-host").first();
        const hostBox = await host.boundingBox();
        expect(hostBox, "the lab's view").not.toBeNull();
        expect(hostBox!.width / size.width).toBeGreaterThanOrEqual(size.canvasShare);
        expect(hostBox!.height).toBeGreaterThanOrEqual(260);

        // Every control of the header, the stage and (one tab at a time below 1280 px) the panels.
        report.push(...(await controlProblems(page, ".toolbar")));
        report.push(...(await controlProblems(page, ".stage")));
        if (wide) {
          report.push(...(await controlProblems(page, ".workspace")));
        } else {
          for (const tab of ["parameters", "explain"] as const) {
            await page.getByTestId(`panel-tab-${tab}`).click();
            await expect(page.locator(`#panel-${tab}`)).toBeVisible();
            report.push(...(await controlProblems(page, ".workspace")));
          }
          // The More menu's items, opened.
          await page.getByTestId("toolbar-more").click();
          await expect(page.getByTestId("export-svg")).toBeVisible();
          report.push(...(await controlProblems(page, ".toolbar-overflow")));
          await page.keyboard.press("Escape");
          await expect(page.getByTestId("export-svg")).toBeHidden();
        }
        expect(report, "controls that are covered, off screen or clipped").toEqual([]);
      });
    }

    test("the four labs' panel sections share one padding and one font", async ({ studio: page }) => {
      const looks: Record<string, string> = {};
      for (const lab of LABS) {
        await openLab(page, lab);
        if (size.width < 1280) await page.getByTestId("panel-tab-parameters").click();
        looks[lab] = await page.evaluate(() => {
          // The first open section (a closed one is drawn with a smaller bottom padding).
          const section = document.querySelector(
            "#panel-parameters details.panel-section[open], #panel-parameters section.panel-section",
          );
          const title = section?.querySelector("summary h3, h3");
          const field = document.querySelector("#panel-parameters .field > label");
          if (!section || !title || !field) return "missing a panel section, its title or a field label";
          const s = getComputedStyle(section);
          const t = getComputedStyle(title);
          const f = getComputedStyle(field);
          // What the eye sees of the panel's padding: the section's inset from the side panel.
          const aside = section.closest("aside")!.getBoundingClientRect();
          const box = section.getBoundingClientRect();
          return [
            `inset ${Math.round(box.left - aside.left)} px`,
            `section padding ${s.paddingTop} ${s.paddingBottom} ${s.paddingLeft}`,
            `title ${t.fontFamily} ${t.fontSize} ${t.fontWeight}`,
            `label ${f.fontFamily} ${f.fontSize} ${f.color}`,
          ].join("; ");
        });
      }
      expect(looks.motion).toBe(looks.path);
      expect(looks.morph).toBe(looks.path);
      expect(looks.ffd).toBe(looks.path);
    });
  });
}

test.describe("the drawer at 1024×768", () => {
  test.use({ viewport: { width: 1024, height: 768 } });

  test("Panels closes the drawer (the canvas takes the width) and reopens it, remembered across a reload", async ({
    studio: page,
  }) => {
    const host = page.locator(".lab-stage .view-host");
    const open = (await host.boundingBox())!;
    await expect(page.getByTestId("drawer-toggle")).toHaveAttribute("aria-expanded", "true");
    await page.getByTestId("drawer-toggle").click();
    await expect(page.locator("#panel-parameters")).toBeHidden();
    await expect(page.locator("#panel-explain")).toBeHidden();
    await expect.poll(async () => (await host.boundingBox())!.width).toBeGreaterThan(open.width + 300);
    await page.reload();
    await expect(page.locator("circle.control-point")).toHaveCount(8);
    await expect(page.locator("#panel-parameters")).toBeHidden();
    await page.getByTestId("drawer-toggle").click();
    await page.getByTestId("panel-tab-explain").click();
    await expect(page.locator("#panel-explain")).toBeVisible();
    await expect(page.locator("#panel-parameters")).toBeHidden();
  });
});
