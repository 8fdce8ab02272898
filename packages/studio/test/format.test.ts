import { describe, expect, it } from "vitest";
import { fieldText } from "../src/ui/format.js";

describe("fieldText", () => {
  it("rounds to 3 decimals and trims trailing zeros, with an ASCII minus", () => {
    expect(fieldText(345.55831)).toBe("345.558");
    expect(fieldText(0.5)).toBe("0.5");
    expect(fieldText(220)).toBe("220");
    expect(fieldText(-1.23456)).toBe("-1.235");
    expect(fieldText(-0.0001)).toBe("0");
    expect(fieldText(Number.NaN)).toBe("");
  });
});
