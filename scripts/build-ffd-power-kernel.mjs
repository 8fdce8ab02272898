// Generates the WebAssembly SIMD kernel of the piecewise power form, the FFD evaluation of every
// lattice other than 3 x 3 x 3 Bernstein (packages/core/src/ffd/wasm): the readable text
// (powerKernel.wat) and its bytes as a TypeScript module (powerKernelBinary.ts), compiled from
// the text by wabt.
//
//   node scripts/build-ffd-power-kernel.mjs          writes both files
//   node scripts/build-ffd-power-kernel.mjs --check  exits 1 if either is not what this script writes
//
// The kernel evaluates the nested Horner expression of evaluators/piecewisePowerForm.ts,
// operation for operation and in the same association, two vertices per f64x2 instruction, so
// its results are bit-for-bit the JavaScript loop's (WebAssembly's f64 arithmetic is IEEE 754
// binary64 with round-to-nearest-even, like JavaScript's, and has no fused multiply-add). It
// visits the vertices in runs of one span cell each (wasm/powerKernel.ts sorts a binding's
// vertices by cell once and stores each output at its vertex's index): four vertices per
// iteration, two pairs sharing each coefficient load (a splat), then a pair, then an odd last
// vertex in both lanes, one lane stored.
//
// One function per output type (f64, f32) and per degree along u: 1 to 4 written out as the
// JavaScript loop writes them (c0 + yu c1 + u2 c2 + u3 c3 + u4 c4, left to right), and a Horner
// loop for higher degrees (the loop's default branch).
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import wabtInit from "wabt";

const here = dirname(fileURLToPath(import.meta.url));
const outDir = join(here, "../packages/core/src/ffd/wasm");
const watPath = join(outDir, "powerKernel.wat");
const binaryPath = join(outDir, "powerKernelBinary.ts");

const get = (name) => `(local.get $${name})`;
const set = (name, value) => `(local.set $${name} ${value})`;
const add = (x, y) => `(f64x2.add ${x} ${y})`;
const mul = (x, y) => `(f64x2.mul ${x} ${y})`;
const ZERO = "(f64x2.splat (f64.const 0))";
const COMPONENTS = ["x", "y", "z"];

/** The coefficient of u^k, component comp (x 0, y 1, z 2), of the row at $p, in both lanes. */
const load = (k, comp) => `(v128.load64_splat offset=${8 * (3 * k + comp)} ${get("p")})`;

/**
 * sum_c yu^c C_abc of one component for the vertex group g, as the JavaScript loop writes it for
 * degree pu (c0 + yu c1 + u2 c2 + u3 c3 + u4 c4, left to right), from the coefficients loaded
 * once into $c0 … $c<pu> for every group.
 */
function alongU(pu, g) {
  const powers = [null, get(`yu${g}`), get(`u2${g}`), get(`u3${g}`), get(`u4${g}`)];
  let expression = get("c0");
  for (let k = 1; k <= pu; k++) expression = add(expression, mul(powers[k], get(`c${k}`)));
  return expression;
}

/**
 * The a (s) and b (t) loops for the vertex groups `groups` (each one f64x2 pair, or one vertex
 * in both lanes), all in the run's span cell at $base: each coefficient is loaded once (a splat)
 * and used by every group, so a quad of vertices (groups A and B) reads the cell's block once.
 */
function cellBody(pu, groups) {
  const each = (f) => groups.flatMap((g) => COMPONENTS.map((n, comp) => f(g, n, comp)));
  const step = (pointer, bytes) => set(pointer, `(i32.sub ${get(pointer)} ${bytes})`);
  let row;
  if (pu === "n") {
    // xb = c[q] (q = p + 3 pu); for k = pu - 1 … 0: q -= 3; xb = xb yu + c[q].
    const horner = (first) =>
      COMPONENTS.map(
        (n, comp) =>
          `${set("c0", `(v128.load64_splat offset=${8 * comp} ${get("q")})`)}
              ${groups.map((g) => set(`${n}b${g}`, first ? get("c0") : add(mul(get(`${n}b${g}`), get(`yu${g}`)), get("c0")))).join("\n              ")}`,
      ).join("\n              ");
    row = `
            ${set("q", `(i32.add ${get("p")} ${get("topU")})`)}
            ${horner(true)}
            ${set("k", get("pu"))}
            (block $kDone (loop $kLoop
              (br_if $kDone (i32.eqz ${get("k")}))
              ${set("k", `(i32.sub ${get("k")} (i32.const 1))`)}
              ${step("q", "(i32.const 24)")}
              ${horner(false)}
              (br $kLoop)))
            ${each((g, n) => set(`${n}a${g}`, add(mul(get(`${n}a${g}`), get(`yt${g}`)), get(`${n}b${g}`)))).join("\n            ")}`;
  } else {
    row = COMPONENTS.map(
      (n, comp) => `
            ${Array.from({ length: pu + 1 }, (_, k) => set(`c${k}`, load(k, comp))).join("\n            ")}
            ${groups.map((g) => set(`${n}a${g}`, add(mul(get(`${n}a${g}`), get(`yt${g}`)), alongU(pu, g)))).join("\n            ")}`,
    ).join("");
  }
  return `
        ${set("pa", `(i32.add ${get("base")} (i32.mul ${get("ps")} ${get("rowT")}))`)}
        ${set("a", get("ps"))}
        ${each((g, n) => set(`${n}${g}`, ZERO)).join("\n        ")}
        (block $aDone (loop $aLoop
          ${each((g, n) => set(`${n}a${g}`, ZERO)).join("\n          ")}
          ${set("p", `(i32.add ${get("pa")} (i32.mul ${get("pt")} ${get("rowU")}))`)}
          ${set("b", get("pt"))}
          (block $bDone (loop $bLoop${row}
            (br_if $bDone (i32.eqz ${get("b")}))
            ${set("b", `(i32.sub ${get("b")} (i32.const 1))`)}
            ${step("p", get("rowU"))}
            (br $bLoop)))
          ${each((g, n) => set(`${n}${g}`, add(mul(get(`${n}${g}`), get(`ys${g}`)), get(`${n}a${g}`)))).join("\n          ")}
          (br_if $aDone (i32.eqz ${get("a")}))
          ${set("a", `(i32.sub ${get("a")} (i32.const 1))`)}
          ${step("pa", get("rowT"))}
          (br $aLoop)))`;
}

/** Address of column `name` at vertex $v + offset (f64 columns; the permutation is i32). */
const at = (name, offset, bytes = 8) =>
  `(i32.add ${get(`c${name}`)} (i32.shl (i32.add ${get("v")} (i32.const ${offset})) (i32.const ${bytes === 8 ? 3 : 2})))`;

/** Loads of group g's coordinates (lanes $v + offset and the next, or one vertex in both lanes). */
function coordinates(g, offset, pair) {
  const column = (name) =>
    set(`${name}${g}`, pair ? `(v128.load ${at(name, offset)})` : `(v128.load64_splat ${at(name, offset)})`);
  return `${["ys", "yt", "yu"].map(column).join("\n        ")}
        ${set(`u2${g}`, mul(get(`yu${g}`), get(`yu${g}`)))}
        ${set(`u3${g}`, mul(get(`u2${g}`), get(`yu${g}`)))}
        ${set(`u4${g}`, mul(get(`u2${g}`), get(`u2${g}`)))}`;
}

/**
 * Output of group g: rest + w D, or rest itself where w = 0 (the loop's `continue`), each lane
 * stored at its vertex's own place (the permutation column: the runs visit vertices cell by cell).
 */
function store(type, g, offset, lanes) {
  const size = type === "f64" ? 8 : 4;
  const column = (name) =>
    lanes === 2 ? `(v128.load ${at(name, offset)})` : `(v128.load64_splat ${at(name, offset)})`;
  const lines = [
    set("w", column("w")),
    set("wZero", `(f64x2.eq ${get("w")} ${ZERO})`),
    ...COMPONENTS.map((n) => set(`r${n}`, column(`r${n}`))),
    ...COMPONENTS.map((n) =>
      set(
        `o${n}`,
        `(v128.bitselect ${get(`r${n}`)} ${add(get(`r${n}`), mul(get("w"), get(`${n}${g}`)))} ${get("wZero")})`,
      ),
    ),
  ];
  for (let lane = 0; lane < lanes; lane++) {
    lines.push(
      set(
        "o",
        `(i32.add ${get("out")} (i32.mul (i32.load ${at("perm", offset + lane, 4)}) (i32.const ${3 * size})))`,
      ),
    );
    COMPONENTS.forEach((n, comp) => {
      const value = `(f64x2.extract_lane ${lane} ${get(`o${n}`)})`;
      lines.push(
        type === "f64"
          ? `(f64.store offset=${size * comp} ${get("o")} ${value})`
          : `(f32.store offset=${size * comp} ${get("o")} (f32.demote_f64 ${value}))`,
      );
    });
  }
  return lines.join("\n        ");
}

function deformFunction(type, pu) {
  const groupLocals = ["ys", "yt", "yu", "u2", "u3", "u4", "x", "y", "z", "xa", "ya", "za", "xb", "yb", "zb"];
  const v128 = [
    ...["A", "B"].flatMap((g) => groupLocals.map((n) => `${n}${g}`)),
    ...["c0", "c1", "c2", "c3", "c4", "w", "wZero", "rx", "ry", "rz", "ox", "oy", "oz"],
  ];
  const i32 = ["r", "v", "end", "base", "a", "b", "k", "pa", "p", "q", "o", "topU"];
  const run = (field) =>
    `(i32.load offset=${4 * field} (i32.add ${get("runs")} (i32.mul ${get("r")} (i32.const 12))))`;
  return `
  ;; ${type} output, degree ${pu === "n" ? "pu (any, Horner)" : pu} along u.
  (func (export "deform_${type}_u${pu}")
    (param $runs i32) (param $runCount i32) (param $ps i32) (param $pt i32) (param $pu i32)
    (param $rowU i32) (param $rowT i32) (param $table i32)
    (param $cys i32) (param $cyt i32) (param $cyu i32) (param $cw i32)
    (param $crx i32) (param $cry i32) (param $crz i32) (param $cperm i32) (param $out i32)
    ${v128.map((n) => `(local $${n} v128)`).join(" ")}
    ${i32.map((n) => `(local $${n} i32)`).join(" ")}
    ${set("topU", `(i32.mul ${get("pu")} (i32.const 24))`)}
    ${set("r", "(i32.const 0)")}
    (block $runsDone (loop $runLoop
      (br_if $runsDone (i32.ge_u ${get("r")} ${get("runCount")}))
      ${set("v", run(0))}
      ${set("end", run(1))}
      ${set("base", `(i32.add ${get("table")} ${run(2)})`)}
      (block $quadsDone (loop $quads
        (br_if $quadsDone (i32.gt_s (i32.add ${get("v")} (i32.const 4)) ${get("end")}))
        ${coordinates("A", 0, true)}
        ${coordinates("B", 2, true)}${cellBody(pu, ["A", "B"])}
        ${store(type, "A", 0, 2)}
        ${store(type, "B", 2, 2)}
        ${set("v", `(i32.add ${get("v")} (i32.const 4))`)}
        (br $quads)))
      (if (i32.le_s (i32.add ${get("v")} (i32.const 2)) ${get("end")})
        (then
        ${coordinates("A", 0, true)}${cellBody(pu, ["A"])}
        ${store(type, "A", 0, 2)}
        ${set("v", `(i32.add ${get("v")} (i32.const 2))`)}))
      (if (i32.lt_s ${get("v")} ${get("end")})
        (then
        ${coordinates("A", 0, false)}${cellBody(pu, ["A"])}
        ${store(type, "A", 0, 1)}))
      ${set("r", `(i32.add ${get("r")} (i32.const 1))`)}
      (br $runLoop)))
  )`;
}

const functions = [];
for (const type of ["f64", "f32"])
  for (const pu of [1, 2, 3, 4, "n"]) functions.push(deformFunction(type, pu));

const wat = `;; Generated by scripts/build-ffd-power-kernel.mjs: do not edit (edit the script and run it).
;; Free-form deformation in piecewise power form (see evaluators/piecewisePowerForm.ts): per
;; vertex, in its span cell's block of coefficient vectors C_abc (xyz f64) at $table + base,
;;   X' = X + w sum_a ys^a (sum_b yt^b (sum_c yu^c C_abc)),   X' = X where w = 0,
;; nested Horner over a (s) and b (t), two vertices per f64x2, four per iteration (two pairs
;; sharing each coefficient load). The vertices are visited cell by cell: $runs holds $runCount
;; runs (i32 first, end, the cell's byte offset in the table) of the columns, which are in cell
;; order; $cperm maps a column position to the vertex's index in the output. Columns (f64,
;; structure of arrays): ys, yt, yu (the coordinates within the span), w, rest x, y, z.
;; $rowU, $rowT: bytes of one row along u and of one block row along t.
(module
  (import "env" "memory" (memory 1))${functions.join("")})
`;

async function compile() {
  const wabt = await wabtInit();
  const module = wabt.parseWat("powerKernel.wat", wat, { simd: true });
  module.resolveNames();
  module.validate();
  const { buffer } = module.toBinary({ write_debug_names: false });
  module.destroy();
  return buffer;
}

function binaryModule(bytes) {
  const lines = [];
  for (let i = 0; i < bytes.length; i += 24)
    lines.push(`  ${Array.from(bytes.subarray(i, i + 24)).join(",")},`);
  return `// Generated by scripts/build-ffd-power-kernel.mjs from powerKernel.wat: do not edit.
/** The WebAssembly binary of powerKernel.wat (${bytes.length} bytes). */
export const POWER_KERNEL_WASM = new Uint8Array([
${lines.join("\n")}
]);
`;
}

const bytes = await compile();
const files = [
  [watPath, wat],
  [binaryPath, binaryModule(bytes)],
];
if (process.argv.includes("--check")) {
  const stale = files.filter(([path, text]) => {
    try {
      return readFileSync(path, "utf8") !== text;
    } catch {
      return true;
    }
  });
  for (const [path] of stale)
    console.error(`${path} is not what scripts/build-ffd-power-kernel.mjs writes; run it`);
  process.exit(stale.length ? 1 : 0);
}
for (const [path, text] of files) writeFileSync(path, text);
console.log(`wrote ${watPath} and ${binaryPath} (${bytes.length} bytes of WebAssembly)`);
