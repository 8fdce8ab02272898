import { type Child, el } from "./dom.js";

/** Where the open/closed state of every collapsible section is remembered (one JSON object). */
export const SECTION_MEMORY_KEY = "animlab.studio.sections.v1";

export interface PanelSectionOptions {
  /**
   * A stable id ("path.curve", "ffd.performance"): the section's remembered open state is
   * stored under it, and it is the section's data-section attribute.
   */
  readonly id: string;
  readonly title: string;
  /** Starts closed unless the user opened it before (e.g. "Performance"). Default: open. */
  readonly closed?: boolean;
  /** data-testid of the section element. */
  readonly testId?: string;
  /** Extra class names for the section (e.g. "speed-controls"). */
  readonly className?: string;
}

function readMemory(): Record<string, boolean> {
  try {
    const raw = globalThis.localStorage?.getItem(SECTION_MEMORY_KEY);
    const parsed: unknown = raw ? JSON.parse(raw) : {};
    return parsed && typeof parsed === "object" ? (parsed as Record<string, boolean>) : {};
  } catch {
    return {};
  }
}

function remember(id: string, open: boolean): void {
  try {
    const memory = readMemory();
    memory[id] = open;
    globalThis.localStorage?.setItem(SECTION_MEMORY_KEY, JSON.stringify(memory));
  } catch {
    // Storage refused (private mode, quota): the section still opens and closes.
  }
}

/**
 * A panel section of every lab: a collapsible <details> whose <summary> is the section's title
 * (keyboard and screen readers get the disclosure for free). Its open state is remembered per
 * id across reloads. Every lab builds its sections with this function, so they share one look
 * (`.panel-section` in styles.css).
 */
export function panelSection(options: PanelSectionOptions, children: Child[]): HTMLDetailsElement {
  const remembered = readMemory()[options.id];
  const open = remembered ?? !options.closed;
  const section = el(
    "details",
    {
      className: options.className ? `panel-section ${options.className}` : "panel-section",
      ...(options.testId ? { testId: options.testId } : {}),
      attrs: { "data-section": options.id },
    },
    [el("summary", { className: "panel-section-title" }, [el("h3", { text: options.title })]), ...children],
  );
  section.open = open;
  section.addEventListener("toggle", () => remember(options.id, section.open));
  return section;
}
