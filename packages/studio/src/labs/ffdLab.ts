import { type FfdScene, parseSceneOfKind } from "@animlab/core";
import { registerStudioAnimations } from "../export/studioAnimations.js";
import { authoringActions, keyMarksOf } from "../ffd/authoringActions.js";
import { DeformersPanel } from "../ffd/deformersPanel.js";
import { FfdActions } from "../ffd/ffdActions.js";
import { ffdLatticeAnimation } from "../ffd/ffdAnimationExport.js";
import { triangleCount, vertexCount } from "../ffd/ffdCounts.js";
import "../ffd/ffd.css";
import { FfdExplainPanel } from "../ffd/ffdExplainPanel.js";
import {
  LATTICE_PRESETS,
  withDivisions,
  withLatticeFitted,
  withLatticeReset,
  withMeshFile,
} from "../ffd/ffdSceneEdits.js";
import { FFD_SCENE_MODEL } from "../ffd/ffdSceneModel.js";
import { type FfdPanelActions, FfdSettingsPanel } from "../ffd/ffdSettingsPanel.js";
import { FfdTimeline } from "../ffd/ffdTimeline.js";
import type { FfdView } from "../ffd/ffdView.js";
import { KeyframesPanel } from "../ffd/keyframesPanel.js";
import { meshFileFormat } from "../ffd/meshFileNames.js";
import type { MeshStore } from "../ffd/meshStore.js";
import { FfdSelectionTools } from "../ffd/selectionTools.js";
import { t } from "../i18n/index.js";
import { downloadBlob } from "../io/download.js";
import { fileStem } from "../io/fileName.js";
import { Emitter } from "../state/emitter.js";
import { FfdSelection } from "../state/ffdSelection.js";
import { InteractionState } from "../state/interaction.js";
import { setMeshFileResolver } from "../state/meshFileResolver.js";
import { clockPlayback, PlaybackClock } from "../state/playbackClock.js";
import type { ProposeOptions } from "../state/sceneStore.js";
import { el } from "../ui/dom.js";
import { installLabFileDrop } from "../ui/fileDrop.js";
import { formatFixed } from "../ui/format.js";
import { errorMessage } from "../ui/statusBar.js";
import { sceneLab } from "./lab.js";
import type { LabContext, LabStartup } from "./labContext.js";
import { createLabStore } from "./labStore.js";
import { LazyView } from "./lazyView.js";

/** "P000, P121": control points by their indices i, j, k (the catalog's list separator). */
function pointNames(points: readonly (readonly number[])[]): string {
  return points.map((p) => `P${p.join("")}`).join(t("ffd:listSeparator"));
}

function minimalFfdScene(): FfdScene {
  return parseSceneOfKind({ version: 1, kind: "ffd" }, "ffd");
}

/**
 * The FFD lab (free-form deformation, Sederberg and Parry 1986): a mesh inside a lattice of
 * control points. Drag control points (TransformControls) and the mesh follows; play the
 * scene's lattice animation; fold-over in red; the Explain panel shows a vertex's (s, t, u) and
 * its weights. Drag a point of the mesh itself (direct manipulation); open OBJ, STL, PLY and
 * glTF/GLB meshes (kept in IndexedDB for reloads); export the animation through the shared
 * "Export animation…" dialog (frames rendered by the 3D view). All the math is core's (FreeFormDeformation, LatticeAnimation); edits are
 * validated by core's parseSceneOfKind(…, "ffd"), one undo step each.
 */
export function createFfdLab(context: LabContext): LabStartup {
  const { status } = context;
  const { store, restored } = createLabStore(FFD_SCENE_MODEL, context, minimalFfdScene);
  const interaction = new InteractionState();
  const changed = new Emitter<void>();
  /**
   * The lab's time (not part of the scene, not undoable): the shared PlaybackClock, as in the
   * Motion and Morph labs, looping over the scene's duration as the FFD lab always has.
   */
  const clock = new PlaybackClock();
  clock.loop = true;
  clock.setDuration(store.scene.animation.duration);
  clock.changed.on(() => changed.emit());
  store.changed.on(() => {
    clock.setDuration(store.scene.animation.duration);
    changed.emit();
  });
  /**
   * The selected control points (state/ffdSelection.ts); the primary one (the last picked) is
   * also the interaction's selection, so the studio's Delete and Escape act on it (Escape clears
   * the whole selection).
   */
  const selection = new FfdSelection();
  const setSelection = (next: readonly number[]) => {
    selection.set(next);
    interaction.select(selection.primary);
  };
  interaction.changed.on(() => {
    if (interaction.selected !== null || selection.size === 0) return;
    selection.set([]);
    changed.emit();
  });
  let hovered: number | null = null;
  let refit = true;
  /** Drag mode (not part of the scene): points of the mesh (direct manipulation) or control points. */
  let directMode = false;
  /** The mesh store (loaded with the first mesh file); files being loaded or not found there. */
  let meshes: MeshStore | null = null;
  const meshFiles = new Map<string, "loading" | "missing" | "failed">();
  const loadMeshStore = async () => {
    meshes ??= (await import("../ffd/meshStore.js")).meshStore;
    return meshes;
  };
  // The Versions… panel draws FFD versions of imported meshes from this store too.
  setMeshFileResolver(async (path) => (await (await loadMeshStore()).load(path))?.mesh ?? null);

  /**
   * True when the scene's mesh can be shown now. A mesh file not in memory is loaded from this
   * browser's store (IndexedDB) and the lab redrawn; one the store lacks is named in an error.
   */
  const meshReady = (scene: FfdScene): boolean => {
    if (scene.mesh.type !== "file") return true;
    const { path } = scene.mesh;
    if (meshes?.resolved(path)) return true;
    if (meshFiles.has(path)) return false;
    meshFiles.set(path, "loading");
    status.info(t("ffd:lab.loadingMesh", { path }));
    loadMeshStore()
      .then((store) => store.load(path))
      .then((file) => {
        if (file) {
          meshFiles.delete(path);
          status.clear();
          refit = true;
          changed.emit();
        } else {
          meshFiles.set(path, "missing");
          status.error(t("ffd:lab.meshNotStored", { path }));
        }
      })
      .catch((error: unknown) => {
        meshFiles.set(path, "failed");
        status.error(t("ffd:lab.meshFailed", { message: errorMessage(error) }), t("ffd:lab.meshFailedFix"));
      });
    return false;
  };

  /**
   * Open mesh… (or a dropped file): the file is read by three.js's loaders and checked (meshFiles)
   * and kept in the mesh store before the scene names it, so a refused file changes nothing.
   */
  const importMesh = async (file: File): Promise<void> => {
    try {
      const { checkMeshFileSize, parseMeshFile } = await import("../ffd/meshFiles.js");
      checkMeshFileSize(file.name, file.size);
      const bytes = await file.arrayBuffer();
      const mesh = await parseMeshFile(file.name, bytes);
      // The scene and its fitted lattice must be valid for this mesh before anything is kept.
      const { checkMeshScene } = await import("../ffd/ffdEdits.js");
      checkMeshScene(FFD_SCENE_MODEL.parse(withMeshFile(store.scene, file.name)), mesh.positions);
      await (await loadMeshStore()).add(file.name, bytes, mesh);
      meshFiles.delete(file.name);
      if (edit(t("ffd:edits.openMesh", { name: file.name }), (scene) => withMeshFile(scene, file.name))) {
        setSelection([]);
        hovered = null;
        refit = true;
        status.info(
          t("ffd:lab.openedMesh", {
            name: file.name,
            vertices: vertexCount(mesh.positions.length / 3),
            triangles: triangleCount(mesh.indices.length / 3),
          }),
        );
      }
      changed.emit();
    } catch (error) {
      status.error(t("ffd:lab.openMeshError", { message: errorMessage(error) }));
    }
  };

  // Every edit, the lab's own and its panels', goes through the shared scene actions.
  const actions = new FfdActions(
    store,
    interaction,
    status,
    () => view.loaded,
    (blob, extension) => download(blob, extension),
    () => {
      clock.pause();
      clock.seek(0);
      setSelection([]);
      hovered = null;
      refit = true;
    },
  );
  const edit = (what: string, make: (scene: FfdScene) => FfdScene, options: ProposeOptions = {}): boolean =>
    actions.edit(what, make, options);
  // Box select, G/R/S, the gizmo's modes and the Lattice box fields (ffd/selectionTools.ts).
  const tools = new FfdSelectionTools({ edit, closeGroup: () => store.closeGroup() });

  // Core's FFD edits (ffdEdits.ts) come with the view: its callbacks below run once both are
  // loaded, so the 2D labs' first load carries no FFD math.
  const view = new LazyView<FfdView>(
    async () => {
      const [{ FfdView: View }, edits] = await Promise.all([
        import("../ffd/ffdView.js"),
        import("../ffd/ffdEdits.js"),
      ]);
      const { withShownLatticeChange } = edits;
      return new View({
        moved(indices, delta) {
          const target = view.loaded!;
          const points = indices.map((i) => target.pointIndex(i));
          edit(t("ffd:edits.move", { points: pointNames(points) }), (scene) =>
            withShownLatticeChange(
              scene,
              target.restPositions,
              clock.time,
              points.map((point) => ({ point, delta })),
            ),
          );
        },
        meshDragged(vertex, changes) {
          const target = view.loaded!;
          const moves = changes.map(({ index, delta }) => ({ point: target.pointIndex(index), delta }));
          edit(t("ffd:edits.dragVertex", { vertex }), (scene) =>
            withShownLatticeChange(scene, target.restPositions, clock.time, moves),
          );
          changed.emit(); // shows the stored scene (or the old one if the change was refused)
        },
        selected(indices) {
          setSelection(indices);
          changed.emit();
        },
        hovered(vertex) {
          if (vertex === null || vertex === hovered) return;
          hovered = vertex; // the last vertex pointed at stays explained
          changed.emit();
        },
        redrawn() {
          changed.emit();
        },
        error(message) {
          status.error(message);
        },
      });
    },
    (loaded) => {
      loaded.setDirectMode(directMode);
      loaded.connectTools(tools);
      viewHost.append(loaded.element);
      refit = true;
      changed.emit();
    },
    (error) => status.error(t("ffd:lab.viewUnavailable", { message: errorMessage(error) })),
  );

  registerStudioAnimations("ffd", () => [
    ffdLatticeAnimation(
      () => view.loaded,
      () => changed.emit(),
    ),
  ]);

  const download = (blob: Blob, extension: string) => {
    const name = `${fileStem(store.scene.title)}.${extension}`;
    downloadBlob(blob, name);
    status.info(t("ffd:lab.exported", { name }));
  };

  const panelActions: FfdPanelActions = {
    setDivision(axis, value) {
      const divisions = [...store.scene.lattice.divisions] as [number, number, number];
      if (divisions[axis] === value) return true;
      divisions[axis] = value;
      const ok = edit(t("ffd:edits.divisions"), (scene) => withDivisions(scene, divisions), {
        mergeKey: `ffd-divisions-${axis}`,
      });
      if (ok) setSelection([]);
      return ok;
    },
    endDivision() {
      store.closeGroup();
    },
    setPreset(preset) {
      const divisions = [...LATTICE_PRESETS[preset]] as [number, number, number];
      const ok = edit(t("ffd:edits.preset", { preset: t(`ffd:settings.presets.${preset}`) }), (scene) =>
        withDivisions(scene, divisions),
      );
      if (ok) setSelection([]);
    },
    fitLattice() {
      if (edit(t("ffd:edits.fit"), withLatticeFitted)) refit = true;
    },
    setLattice(field, value) {
      edit(t(field === "basis" ? "ffd:edits.basis" : "ffd:edits.outside"), (scene) => ({
        ...scene,
        lattice: { ...scene.lattice, [field]: value },
      }));
    },
    setMesh(name) {
      const resolution = store.scene.mesh.type === "builtin" ? store.scene.mesh.resolution : 48;
      if (
        edit(
          t("ffd:edits.mesh"),
          (scene) => ({ ...scene, mesh: { type: "builtin", name, resolution } }) as FfdScene,
        )
      ) {
        setSelection([]);
        hovered = null;
        refit = true;
      }
    },
    setDirectMode(on) {
      directMode = on;
      view.loaded?.setDirectMode(on);
      changed.emit();
    },
    openMesh(file) {
      void importMesh(file);
    },
    setDisplay(field, value) {
      edit(t(field === "showLattice" ? "ffd:edits.showLattice" : "ffd:edits.showFoldOver"), (scene) => ({
        ...scene,
        display: { ...scene.display, [field]: value },
      }));
    },
    resetLattice() {
      edit(t("ffd:edits.resetLattice"), withLatticeReset);
    },
    exportObj() {
      const target = view.loaded;
      if (!target) return;
      download(new Blob([target.exportObj()], { type: "model/obj" }), "obj");
    },
    exportGlb() {
      const target = view.loaded;
      if (!target) return;
      target
        .exportGlb()
        .then((buffer) => download(new Blob([buffer], { type: "model/gltf-binary" }), "glb"))
        .catch((error: unknown) => status.error(t("ffd:lab.glbFailed", { message: errorMessage(error) })));
    },
    measure() {
      const target = view.loaded;
      if (!target) return;
      settings.showMeasured(t("ffd:performance.measuring"));
      setTimeout(() => {
        const results = target.measure(store.scene, clock.time);
        const { divisions, basis } = store.scene.lattice;
        const [l, m, n] = divisions;
        settings.showMeasured(
          [
            t("ffd:performance.measuredLattice", {
              a: l + 1,
              b: m + 1,
              c: n + 1,
              basis: t(`ffd:settings.bases.${basis}`),
            }),
            ...results.map((r) =>
              t("ffd:performance.measuredMesh", {
                mesh: t(`ffd:performance.meshes.${r.mesh}`),
                vertices: vertexCount(r.vertices),
                ms: formatFixed(r.deformMs, 1),
              }),
            ),
          ].join("\n"),
        );
      }, 0);
    },
    togglePlay() {
      clock.toggle(); // from the start again once the end was reached
    },
    seek(t) {
      // Scrubbing pauses playback (as it always did in this lab).
      clock.pause();
      clock.seek(t);
    },
  };

  // Keyframes, Deformers and the timeline's key marks (ffd/authoringActions.ts): scene edits
  // through `edit`, one undo step per entry or drag.
  const authoring = authoringActions({
    edit,
    scene: () => store.scene,
    time: () => clock.time,
    seek: (t) => panelActions.seek(t),
    closeGroup: () => store.closeGroup(),
    restPositions: () => view.loaded?.restPositions ?? null,
    error: (message) => status.error(message),
  });
  const keyframes = new KeyframesPanel(authoring);
  const deformers = new DeformersPanel(authoring);
  const settings = new FfdSettingsPanel(panelActions, [keyframes.element, deformers.element], tools);
  const timeline = new FfdTimeline({ ...panelActions, ...authoring, seek: panelActions.seek });
  const explain = new FfdExplainPanel();
  const viewHost = el("div", { className: "view-host", testId: "ffd-view-host" });
  // A mesh file dropped on the view opens as the lab's mesh (other files go on to the page's drop).
  installLabFileDrop(
    viewHost,
    (file) => meshFileFormat(file.name) !== null,
    (file) => void importMesh(file),
  );

  const selectionText = (target: FfdView) =>
    selection.size === 0
      ? t("ffd:lab.noSelection")
      : t("ffd:lab.selected", { points: pointNames(selection.indices.map((i) => target.pointIndex(i))) });

  const render = () => {
    const scene = store.scene;
    const duration = scene.animation.duration;
    settings.update(scene, directMode);
    keyframes.update(scene, clock.time);
    deformers.update(scene, clock.time);
    timeline.update(clock.time, duration, clock.playing, scene.animation.fps, keyMarksOf(scene));
    if (!meshReady(scene)) return;
    const target = view.get();
    if (!target) return;
    target.show(scene, clock.time, selection.indices, refit, hovered);
    refit = false;
    settings.showStats(target.stats, selectionText(target));
    explain.update(hovered === null ? null : target.vertexInfo(hovered), target.stats);
  };

  const lab = sceneLab(
    {
      kind: "ffd",
      title: t("ffd:title"),
      summary: t("labs.ffd.summary"),
      hint: t("ffd:hint"),
      panels: {
        parameters: el("div", { className: "lab-parameters" }, [settings.element]),
        stage: el("div", { className: "ffd-stage", testId: "ffd-stage" }, [viewHost, timeline.element]),
        explain: el("div", { className: "lab-explain" }, [explain.element]),
      },
      commands: actions,
      store,
      changed,
      render,
      load: (scene, from) => actions.load(scene, from),
      playback: clockPlayback(clock, () => store.scene.animation.fps),
      hidden() {
        clock.pause();
      },
    },
    status,
  );
  return { lab, ...restored };
}
