import { loadNamespaces } from "../i18n/index.js";
import type { LabKind } from "../state/editableScene.js";
import { Emitter } from "../state/emitter.js";
import type { Lab } from "./lab.js";
import type { LabContext, LabFactory, LabStartup } from "./labContext.js";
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
  private readonly fetching = new Map<LabKind, Promise<LabFactory>>();
  private readonly building = new Map<LabKind, Promise<LabStartup>>();
  private context: LabContext | null = null;

  constructor(private readonly entries: readonly LabEntry[]) {}

  /** The lab of `kind` if it has been built. */
  get(kind: LabKind): Lab | undefined {
    return this.built.find((lab) => lab.kind === kind);
  }

  /**
   * Fetches the code and the messages of the lab of `kind` (once), without creating it: the
   * studio starts the opened lab's fetch before its own start-up work. The lab's messages come
   * first: its module-level code may look them up as it is evaluated. A failed fetch (offline
   * before the service worker cached the chunk) is not remembered: the next call tries again.
   */
  fetch(kind: LabKind): Promise<LabFactory> {
    const pending = this.fetching.get(kind);
    if (pending) return pending;
    const entry = this.entries.find((candidate) => candidate.kind === kind);
    if (!entry) return Promise.reject(new Error(`animlab studio: no lab opens "${kind}" scenes`));
    const fetching = loadNamespaces(entry.namespaces).then(() => entry.load());
    fetching.catch(() => this.fetching.delete(kind));
    this.fetching.set(kind, fetching);
    return fetching;
  }

  /** From now on labs are created with `context` (the studio's status line, storage, examples). */
  start(context: LabContext): void {
    this.context = context;
  }

  /**
   * The lab of `kind` and what became of its autosave, fetching and creating it on the first
   * call (after `start`); later calls give the same.
   */
  build(kind: LabKind): Promise<LabStartup> {
    const pending = this.building.get(kind);
    if (pending) return pending;
    const building = this.fetch(kind).then((create) => {
      if (!this.context) throw new Error("animlab studio: a lab was built before the studio started");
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
