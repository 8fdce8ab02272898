import type { Scene } from "@animlab/core";
import type { LabKind } from "../state/editableScene.js";
import type { Emitter } from "../state/emitter.js";
import type { InteractionState } from "../state/interaction.js";

/**
 * What the studio's toolbar, shortcuts and file drop ask of the open lab. A lab's
 * StudioActions provides all of it.
 */
export interface LabCommands {
  readonly interaction: InteractionState;
  readonly store: { readonly canUndo: boolean; readonly canRedo: boolean };
  undo(): void;
  redo(): void;
  save(): void;
  exportSvg(): void;
  exportPng(): Promise<void>;
  fitView(): void;
  deleteSelected(): void;
}

/** Where a lab's panels go in the studio's layout. */
export interface LabPanels {
  /** Left column: the lab's parameters. */
  readonly parameters: HTMLElement;
  /** Centre: the lab's views (above the shared status line). */
  readonly stage: HTMLElement;
  /** Right column: the lab's Explain panel. */
  readonly explain: HTMLElement;
}

/**
 * One lab of the studio (Path lab, Motion lab; later Morph, FFD): it opens the scenes of one
 * kind, has its own store with undo/redo and autosave, its own panels and views. The studio
 * shows one lab at a time (app/studio.ts) and sends scenes to the lab of their kind.
 */
export interface Lab {
  readonly kind: LabKind;
  /** "Motion lab": the switcher's label. */
  readonly title: string;
  /** One line on what the lab is for (the switcher's tooltip). */
  readonly summary: string;
  readonly panels: LabPanels;
  readonly commands: LabCommands;
  /** The lab's current scene (validated by core). */
  readonly scene: Scene;
  /** Fires when the lab needs drawing: its scene, selection, hover or time changed. */
  readonly changed: Emitter<void>;
  /**
   * Opens `scene` (an example, a file): one undo step in this lab. A scene of another kind, or
   * one the lab refuses, shows the error and leaves the lab's scene as it was.
   */
  open(scene: Scene, from: string): boolean;
  /** Draws the lab now (the studio calls it once per animation frame when it changed). */
  render(): void;
  /** The lab is shown (true) or hidden (false): e.g. the Motion lab pauses playback. */
  setActive(active: boolean): void;
}
