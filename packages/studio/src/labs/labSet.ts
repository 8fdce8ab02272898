import { loadNamespaces } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import { Emitter } from "../state/emitter.js";
import type { Lab } from "./lab.js";
import type { LabContext, LabStartup } from "./labContext.js";
import type { LabEntry } from "./registry.js";

/**
 * The labs built so far: a lab's code is fetched and the lab created the first time it is
 * opened (issue 17: a first visit loads the shell and one lab), and then kept, with its store,
 * undo history and views, for the rest of the visit (switching back shows the work as it was
 * left). `built` is the live list the studio's commands search.
 */
export class LabSet {
  /** The labs created so far, in the order they were built. */
  readonly built: Lab[] = [];
  /** Fires once per lab, when it has been created (its startup says what became of its autosave). */
  readonly added = new Emitter<LabStartup>();
  private readonly building = new Map<LabKind, Promise<LabStartup>>();

  constructor(
    private readonly entries: readonly LabEntry[],
    private readonly context: LabContext,
  ) {}

  /** The lab of `kind` if it has been built. */
  get(kind: LabKind): Lab | undefined {
    return this.built.find((lab) => lab.kind === kind);
  }

  /**
   * The lab of `kind` and what became of its autosave, fetching and creating it on the first
   * call; later calls give the same. A failed fetch (offline before the service worker cached the chunk) is not remembered:
   * the next call tries again.
   */
  build(kind: LabKind): Promise<LabStartup> {
    const pending = this.building.get(kind);
    if (pending) return pending;
    const entry = this.entries.find((candidate) => candidate.kind === kind);
    if (!entry) return Promise.reject(new Error(`animlab studio: no lab opens "${kind}" scenes`));
    // The lab's messages first: its module-level code may look them up as it is evaluated.
    const building = loadNamespaces(entry.namespaces)
      .then(() => entry.load())
      .then((create) => {
        const startup = create(this.context);
        this.built.push(startup.lab);
        this.added.emit(startup);
        return startup;
      });
    building.catch(() => this.building.delete(kind));
    this.building.set(kind, building);
    return building;
  }
}
