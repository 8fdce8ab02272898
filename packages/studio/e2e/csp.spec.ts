import { exampleScene, expect, test } from "./fixtures.js";

// The built page carries a strict Content-Security-Policy (vite.config.ts injects it at build).

/** Records every CSP violation the page reports, from before its first script runs. */
const RECORD_VIOLATIONS = () => {
  const seen: string[] = [];
  (window as unknown as { __cspViolations: string[] }).__cspViolations = seen;
  document.addEventListener("securitypolicyviolation", (event) =>
    seen.push(`${event.violatedDirective} ${event.blockedURI}`),
  );
};

test("the built page has the strict policy, and no lab breaks it", async ({ page }) => {
  await page.addInitScript(RECORD_VIOLATIONS);
  const errors: string[] = [];
  page.on("pageerror", (error) => errors.push(error.message));
  await page.goto("./");
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute("content");
  for (const directive of [
    "default-src 'self'",
    "script-src 'self' 'wasm-unsafe-eval'",
    "style-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "img-src 'self' data: blob:",
  ]) {
    expect(policy).toContain(directive);
  }
  expect(policy).not.toMatch(/script-src[^;]*('unsafe-inline'|'unsafe-eval')/);
  // Every lab draws (3D views, workers, SVG) without a violation.
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  for (const lab of ["motion", "morph", "ffd", "path"]) {
    await page.getByTestId(`lab-${lab}`).click();
    await expect(page.locator(".studio")).toHaveAttribute("data-lab", lab);
  }
  await page.getByTestId("lab-ffd").click();
  await expect(page.locator("canvas").first()).toBeVisible();
  await page.waitForTimeout(500);
  expect(
    await page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations),
  ).toEqual([]);
  expect(errors).toEqual([]);

  // The policy is enforced: an inline script and an inline event handler do not run.
  await page.evaluate(() => {
    const script = document.createElement("script");
    script.textContent = "window.__inlineRan = 1";
    document.head.append(script);
    const img = document.createElement("img");
    img.setAttribute("onerror", "window.__inlineRan = 2");
    img.src = "data:,not-an-image";
    document.body.append(img);
  });
  await expect
    .poll(() =>
      page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations.length),
    )
    .toBeGreaterThanOrEqual(2);
  expect(
    await page.evaluate(() => (window as unknown as { __inlineRan?: number }).__inlineRan),
  ).toBeUndefined();
  // 'wasm-unsafe-eval' lets WebAssembly compile (core's FFD kernel) but not JavaScript strings.
  const compiled = await page.evaluate(async () => {
    // The smallest module: magic number and version.
    const empty = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]);
    const wasm = await WebAssembly.compile(empty).then(
      () => "compiled",
      (error: Error) => error.message,
    );
    let evaluated = "ran";
    try {
      // biome-ignore lint/security/noGlobalEval: the policy must block it
      globalThis.eval("1 + 1");
    } catch (error) {
      evaluated = (error as Error).name;
    }
    let constructed = "ran";
    try {
      new Function("return 1")();
    } catch (error) {
      constructed = (error as Error).name;
    }
    return { wasm, evaluated, constructed };
  });
  expect(compiled).toEqual({ wasm: "compiled", evaluated: "EvalError", constructed: "EvalError" });
});

test("a scene whose title and file name carry script payloads runs nothing and shows them as text", async ({
  page,
}) => {
  await page.addInitScript(RECORD_VIOLATIONS);
  await page.goto("./");
  await expect(page.locator("circle.control-point")).toHaveCount(8);
  const title = `<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>`;
  const fileName = `<img src=x onerror=window.__pwned=3>.json`;
  await page.getByTestId("open-file").setInputFiles({
    name: fileName,
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify({ ...exampleScene("morph-rectangles"), title })),
  });
  await expect(page.locator(".studio")).toHaveAttribute("data-lab", "morph");
  await expect.poll(() => page.title()).toContain(title);
  // The same names in a scene that is refused: the error names the file, as text.
  const bad: Record<string, unknown> = { ...exampleScene("path-reference"), title };
  (bad.path as { curve: { tension: number } }).curve.tension = 7;
  await page.getByTestId("open-file").setInputFiles({
    name: fileName,
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify(bad)),
  });
  const status = page.getByTestId("status");
  await expect(status).toContainText(fileName);
  await expect(status).toContainText("path.curve.tension");
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
  expect(await page.locator('img[src="x"]').count()).toBe(0);
  expect(await page.locator("body script:not([src])").count()).toBe(0);
  expect(
    await page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations),
  ).toEqual([]);
});
