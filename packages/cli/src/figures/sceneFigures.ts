import { basename, extname, resolve } from "node:path";
import { motionSceneDrawing, pathSceneDrawing, type Scene } from "@animlab/core";
import type { AnimationSettings } from "@animlab/core/animation";
import { CliError, EXIT_BAD_INPUT } from "../exitCodes.js";
import { readSceneFile } from "../sceneFile.js";
import {
  arcLengthErrorTable,
  CAR_GIF,
  carGifFrames,
  motionFrameSource,
  speedPlots,
} from "./arcLengthFigures.js";
import { ffdFigures } from "./ffdFigures.js";
import type { Figure, FigureSection, FigureTable } from "./figureSet.js";
import { type FiguresMessages, sceneTitle, translateCoreTexts } from "./locales/index.js";
import { morphFigures, qualityTable } from "./morphFigures.js";

/** Samples of the s(t), v(t), a(t) plot of a student's motion (as the examples'). */
const PLOT_SAMPLES = 241;

/** The lab section each scene kind joins. */
const SECTION_OF: Record<Scene["kind"], FigureSection["id"]> = {
  path: "path",
  morph: "morph",
  ffd: "ffd",
  motion: "arclength",
};

/** A student's scene file, read and validated, with the name its figures take. */
export interface StudentScene {
  /** The file as given on the command line. */
  file: string;
  scene: Scene;
  /** The file name without `.json`, made safe for file names and HTML ids: "mine", "我的曲线". */
  stem: string;
}

/** The file name without its extension; characters other than letters, digits, `-`, `_`, `.` become `-`. */
export function sceneStem(file: string): string {
  const stem = basename(file, extname(file))
    .replace(/[^\p{L}\p{N}._-]+/gu, "-")
    .replace(/^[.-]+|-+$/g, "");
  return stem === "" ? "scene" : stem;
}

/** Reads each `--scene` file; an unreadable or invalid one is refused naming the file and field. */
export function readStudentScenes(files: readonly string[]): StudentScene[] {
  return files.map((file) => {
    try {
      return { file, scene: readSceneFile(file), stem: sceneStem(file) };
    } catch (error) {
      if (error instanceof CliError) throw new CliError(`--scene ${error.message}`, error.exitCode);
      throw error;
    }
  });
}

/** One student scene's figures and tables, named `<lab>/<stem>…` after its file. */
function studentFigures(
  { file, scene, stem }: StudentScene,
  m: FiguresMessages,
): { figures: Figure[]; tables: FigureTable[] } {
  const title = sceneTitle(m, scene.title);
  const label = basename(file);
  switch (scene.kind) {
    case "path": {
      const curve = scene.path.curve;
      const curveText =
        curve.type === "cardinal"
          ? m("path.cardinalCurve", { tau: String(curve.tension) })
          : curve.type === "catmull-rom"
            ? m("path.catmullRomCurve", { alpha: String(curve.alpha) })
            : m("path.kochanekBartelsCurve");
      const picture: Figure = {
        kind: "picture",
        name: `path/${stem}`,
        title,
        caption: m("path.sceneCaption", {
          title,
          curve: curveText,
          points: String(scene.path.points.length),
          grain: String(scene.path.grain),
        }),
        draw: () => pathSceneDrawing(scene),
      };
      return { figures: [picture], tables: [] };
    }
    case "morph":
      return {
        figures: morphFigures(`morph/${stem}`, m("scene.morphLabel", { file: label }), scene, m),
        tables: [qualityTable([{ label, scene }], m, `morph-${stem}-quality`)],
      };
    case "ffd": {
      const part = ffdFigures(`ffd/${stem}`, label, scene, resolve(file), m, (title, end, fps) =>
        m("scene.ffdGifCaption", { title, end, fps }),
      );
      return { figures: part.figures, tables: [part.table] };
    }
    case "motion": {
      const duration = String(scene.motion.duration);
      const settings: AnimationSettings = {
        width: scene.display.width,
        height: scene.display.height,
        fps: CAR_GIF.fps,
        duration: scene.motion.duration,
        loop: false,
      };
      const figures: Figure[] = [
        {
          kind: "picture",
          name: `arclength/${stem}`,
          title,
          caption: m("arclength.sceneCaption", {
            title,
            duration,
            markers: String(scene.display.markerCount),
          }),
          draw: () => translateCoreTexts(motionSceneDrawing(scene), m),
        },
        {
          kind: "picture",
          name: `arclength/${stem}-speed`,
          title: m("arclength.speedTitle", { label: title }),
          caption: m("arclength.sceneSpeedCaption", { title, duration, samples: String(PLOT_SAMPLES) }),
          draw: () => speedPlots(scene, title, m),
        },
        {
          kind: "animation",
          name: `arclength/${stem}-motion`,
          title,
          caption: m("arclength.sceneGifCaption", { title, duration, fps: String(CAR_GIF.fps) }),
          frameCount: carGifFrames(scene),
          source: () => motionFrameSource(scene, settings, m),
        },
      ];
      return { figures, tables: [arcLengthErrorTable([scene], m, `arclength-${stem}-error`)] };
    }
  }
}

/**
 * The sections with the student's scenes joined: each scene's figures and tables after the
 * examples' in the section of its kind. Two scenes, or a scene and an example, whose figures
 * would take the same name are refused, naming both.
 */
export function withStudentScenes(
  sections: FigureSection[],
  scenes: readonly StudentScene[],
  m: FiguresMessages,
): FigureSection[] {
  const owner = new Map<string, string>();
  for (const section of sections) {
    for (const f of section.figures) owner.set(f.name, m("errors.builtInExamples"));
    for (const t of section.tables) owner.set(`table:${t.id}`, m("errors.builtInExamples"));
  }
  const added = new Map<FigureSection["id"], { figures: Figure[]; tables: FigureTable[] }>();
  for (const student of scenes) {
    const part = studentFigures(student, m);
    const names = [...part.figures.map((f) => f.name), ...part.tables.map((t) => `table:${t.id}`)];
    for (const name of names) {
      const other = owner.get(name);
      if (other !== undefined) {
        throw new CliError(
          m("errors.sceneClash", { file: student.file, name: name.replace(/^table:/, ""), other }),
          EXIT_BAD_INPUT,
        );
      }
      owner.set(name, m("errors.otherScene", { file: student.file }));
    }
    const id = SECTION_OF[student.scene.kind];
    const into = added.get(id) ?? { figures: [], tables: [] };
    into.figures.push(...part.figures);
    into.tables.push(...part.tables);
    added.set(id, into);
  }
  return sections.map((section) => {
    const extra = added.get(section.id);
    return extra
      ? {
          ...section,
          figures: [...section.figures, ...extra.figures],
          tables: [...section.tables, ...extra.tables],
        }
      : section;
  });
}
