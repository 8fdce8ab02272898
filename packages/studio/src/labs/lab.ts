import type { Scene } from "@animlab/core";
import { t } from "../i18n/index.js";
import type { LabKind, SceneOf } from "../state/editableScene.js";
import type { Emitter } from "../state/emitter.js";
import type { InteractionState } from "../state/interaction.js";
import type { StatusBar } from "../ui/statusBar.js";

/**
 * What the studio's toolbar, shortcuts and file drop ask of the open lab. Every lab's actions
 * provide it through app/sceneActions.ts' SceneActions (the 2D labs' DrawnSceneActions, the
 * FFD lab's FfdActions).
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

/**
 * A lab's timeline, for the studio's keyboard shortcuts: Space plays and pauses, ←/→ step one
 * frame, Home/End jump to the ends. Labs without a timeline (the Path lab) have none.
 */
export interface LabPlayback {
  /** Plays from the current time, or pauses. */
  toggle(): void;
  /** Moves `frames` frames (negative: back), clamped to the timeline; pauses playback. */
  step(frames: number): void;
  /** Jumps to the start or the end; pauses playback. */
  seek(edge: "start" | "end"): void;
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
  /**
   * The lab's own hint line ("Click: add a point · Drag: move …"), shown in the status area
   * while no message is; never another lab's.
   */
  readonly hint: string;
  /** The lab's timeline for Space, ←/→, Home/End (absent: the keys do nothing here). */
  readonly playback?: LabPlayback;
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

/** What a lab module gives `sceneLab` to make its Lab. */
export interface LabParts<K extends LabKind> {
  readonly kind: K;
  readonly title: string;
  readonly summary: string;
  readonly panels: LabPanels;
  readonly commands: LabCommands;
  /** The lab's hint line (see Lab.hint). */
  readonly hint: string;
  /** The lab's timeline (see Lab.playback). */
  readonly playback?: LabPlayback;
  /** The lab's store (the current scene). */
  readonly store: { readonly scene: SceneOf<K> };
  readonly changed: Emitter<void>;
  readonly render: () => void;
  /** Loads a scene of the lab's kind (one undo step) and resets the lab's state; false if refused. */
  load(scene: SceneOf<K>, from: string): boolean;
  /** The lab is hidden (e.g. its playback pauses). */
  hidden?(): void;
}

/**
 * A lab from its parts. `open` refuses a scene of another kind with "<from>: kind: the <title>
 * opens "<kind>" scenes, not "<other>"" in the status area; showing the lab redraws it.
 */
export function sceneLab<K extends LabKind>(parts: LabParts<K>, status: StatusBar): Lab {
  const { kind, title, store, changed } = parts;
  return {
    kind,
    title,
    summary: parts.summary,
    panels: parts.panels,
    commands: parts.commands,
    hint: parts.hint,
    ...(parts.playback ? { playback: parts.playback } : {}),
    get scene() {
      return store.scene;
    },
    changed,
    open(scene, from) {
      if (scene.kind !== kind) {
        status.error(
          t("status.wrongLab", { from, lab: title, kind, sceneKind: scene.kind }),
          t("status.wrongLabFix", { kind: scene.kind }),
        );
        return false;
      }
      return parts.load(scene as SceneOf<K>, from);
    },
    render: parts.render,
    setActive(active) {
      if (active) changed.emit();
      else parts.hidden?.();
    },
  };
}
