/**
 * The `animlab` help (English): the program's, each command's, option's and argument's
 * description, and the texts of commander's own that the CLI replaces (headings, parse errors).
 * Course terms come from the `terms` namespace (the core glossary) by nesting: `$t(terms:tension)`.
 */
export const help = {
  program: {
    description: "Render, sample and validate animlab scene files.",
    lang: "language of messages and help: en or zh-CN (default: from LC_ALL, LC_MESSAGES or LANG; zh_CN.UTF-8 and other zh locales are zh-CN, anything else en)",
    version: "output the version number",
    help: "display help for command",
    helpCommand: "display help for command",
  },
  headings: {
    usage: "Usage:",
    options: "Options:",
    arguments: "Arguments:",
    commands: "Commands:",
    globalOptions: "Global Options:",
  },
  extra: {
    default: "default: {{value}}",
    choices: "choices: {{values}}",
    preset: "preset: {{value}}",
    env: "env: {{name}}",
  },
  commander: {
    afterError: "(run with --help for usage)",
    unknownOption: "error: unknown option '{{flag}}'",
    unknownCommand: "error: unknown command '{{name}}'",
    didYouMean_one: "(Did you mean {{candidates}}?)",
    didYouMean_other: "(Did you mean one of {{candidates}}?)",
    missingArgument: "error: missing required argument '{{name}}'",
    optionMissingArgument: "error: option '{{flags}}' argument missing",
    missingMandatoryOptionValue: "error: required option '{{flags}}' not specified",
    excessArguments_one:
      "error: too many arguments{{where}}. Expected {{expected}} argument but got {{count}}.",
    excessArguments_other:
      "error: too many arguments{{where}}. Expected {{expected}} arguments but got {{count}}.",
    excessArgumentsFor: " for '{{name}}'",
    invalidOptionArgument: "error: option '{{flags}}' argument '{{value}}' is invalid. {{reason}}",
    invalidArgument:
      "error: command-argument value '{{value}}' is invalid for argument '{{name}}'. {{reason}}",
  },
  render: {
    description:
      "Draw a scene to an SVG or PNG picture (the same picture as the studio's export), or render its animation to a GIF, MP4, WebM, AVI (Motion JPEG) or PNG sequence. FFD scenes are drawn in 3D by three.js in headless Chromium (CHROMIUM_PATH, default /usr/bin/chromium): .png (time 0, or --frames N) or an animation; an FFD .svg is the line drawing of `animlab figures` (mesh wire, $t(terms:lattice); time 0 or --frames N).",
    scenes: "scene file (.json); several scenes go into the directory -o names (see --format)",
    output:
      "output: a picture (.svg or .png) or an animation ($t(messages:animationOutputs)); for several scenes, a directory",
    format: "several scenes: write each as <dir>/<name>.<type>, one of {{formats}} (default svg)",
    workers: "several scenes: worker threads (default: one per core)",
    scale: "PNG pixels per SVG pixel",
    animate:
      "animate a path: tension (its Cardinal τ swept from 0 to 1); motion and morph scenes are animated by default",
    fps: "animation: frames per second (default: the scene's own, else {{fps}})",
    duration: "animation: length in seconds (default: the scene's own, else {{duration}})",
    frames: "animation: output only these frames (indices from 0, inclusive)",
    size: "animation: frame size in pixels (default the scene's display size)",
    loop: "animation: cyclic; the end frame is left out and a GIF repeats forever",
    noLoop: "animation: plays once and shows both ends (the default)",
    quiet: "print no progress and no closing line",
    force: "overwrite an existing output file",
  },
  sample: {
    description:
      "Print the evaluated geometry of a scene as JSON: a path's emitted points, segments and their arc lengths, a motion's frames (t, u, s, position, tangent or frame), a morph's in-betweens with quality figures, an FFD's lattice and deformed vertices per frame.",
    scene: "scene file (.json)",
    pretty: "indent the JSON",
    summary: "FFD: per frame only the bounds and fold-over count, not every vertex",
    atT: "path or motion: only the points at these global parameters t = i + u (comma-separated, in [0, segments]), with the lengths",
    atS: "path or motion: only the points at these arc lengths s (comma-separated, in [0, L]), with the lengths",
    digits:
      "round every number to n significant digits (default: the shortest decimal that reads back as the same double)",
    points:
      "FFD: deform this point list (.json [[x,y,z],...] or .csv x,y,z lines; no faces needed) or mesh file instead of the scene's mesh",
    weld: "FFD: join vertices closer than this (scene units); default: none, but a triangle soup (STL, glTF) joins identical corners",
  },
  export: {
    description:
      "Write an FFD scene's deformed mesh (OBJ, GLB or glTF, with normals) at one time, or its whole animation as a glTF with one morph target per frame. A morph or motion scene: its animation as a self-contained animated SVG (.svg, SMIL, no script) or a glTF animation (.glb/.gltf: a motion's translation and rotation channels, a morph's morph targets).",
    scene: "FFD, morph or motion scene file (.json)",
    output: "output: $t(messages:export.formats) (morph or motion: .svg, .glb or .gltf)",
    time: "the deformed mesh at this time (default 0)",
    frame: "the deformed mesh at this frame (from 0, at the scene's fps or --fps)",
    animation:
      "every frame as a glTF animation (.glb or .gltf): morph targets shown one at a time by a STEP weights channel",
    fps: "frames per second for --animation and --frame (default: the scene's)",
    duration: "length for --animation and --frame (default: the scene's)",
    interpolation:
      "a motion's glTF translation channel: LINEAR (default) or CUBICSPLINE with the motion's velocity at every frame",
    quiet: "print no closing line",
    force: "overwrite an existing output file",
  },
  validate: {
    description: "Check scene files against the scene format; print every problem with its JSON path.",
    scenes: "scene files (.json)",
  },
  figures: {
    description:
      "Write every figure, animation and table of the lab report from the built-in examples (SVG + PNG pictures, GIF animations), with index.html and a Markdown report skeleton.",
    out: "output directory",
    quiet: "print no progress and no closing line",
    force: "write into an existing non-empty directory (replacing the set's files)",
    workers: "worker threads that write the figures (default: one per core; 1 writes them in this thread)",
    scene: "add a scene of your own (its figures, animations and tables, named after the file); repeatable",
  },
  report: {
    description:
      "Pack the lab report into one archive: the report skeleton (report.md, the guide's cover and sections), the figures (as `animlab figures`, with your --scene files) and your source tree. The course guide asks for 学号姓名.rar; RAR can only be written by the proprietary rar program, so a .zip is made (Chinese file names kept, UTF-8).",
    student: "your student number and name, e.g. 3200101234张三 (names the archive)",
    source: "your program's source directory (packed under 源代码/)",
    scene: "a scene of your own to add to the figures; repeatable",
    output: "the archive (default <学号姓名>.zip)",
    workers: "worker threads that write the figures (default: one per core)",
    quiet: "print no progress and no closing line",
    force: "replace an existing archive",
  },
  check: {
    description:
      "Compare a student's own program's output with animlab's reference: path (grain points), morph (the in-betweens), ffd (deformed vertices), arclength (the length, A(u) rows, points at arc lengths s). Prints pass/fail at the tolerance, the first mismatch and the usual causes; exit 0 on pass, 1 on fail. See docs/check.md.",
    kind: "{{kinds}}",
    scene: "scene file (.json) with the parameters",
    output: "the student's output: whitespace/CSV columns as a C program prints them, or JSON",
    tolerance: "largest allowed distance per item, in scene units (default 0.001)",
    tension: "path, arclength: the Cardinal τ instead of the scene's",
    grain: "path: points per segment instead of the scene's",
    endpoints: "path: phantom points duplicate or reflect instead of the scene's",
    time: "ffd: time of the compared frame (default: the end of the animation)",
    figure: "write an overlay of reference and output (.svg or .png)",
    submissions: "check every file of a directory on worker threads; print a CSV summary",
    csv: "with --submissions: write the CSV summary to this file",
    workers: "with --submissions: worker threads (default: one per core)",
    json: "print the report as JSON",
    quiet: "print no closing line",
    force: "overwrite an existing --figure or --csv file",
  },
  schema: {
    description: "Print the JSON Schema of scene files (for editors).",
  },
} as const;
