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
// binary64 with round-to-nearest-even, like JavaScript's, and has no fused multiply-add). A
// vertex pair whose two span cells are the same reads each coefficient once (a splat load);
// otherwise each lane reads its own cell (a splat then a lane load). An odd last vertex runs
// the same code with both lanes on it and stores one lane.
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

/**
 * The coefficient of u^k, component comp (x 0, y 1, z 2), of the row at $p0 (and $p1 for the
 * second lane when the pair's cells differ).
 */
function load(k, comp, sameCell) {
  const offset = 8 * (3 * k + comp);
  const splat = `(v128.load64_splat offset=${offset} ${get("p0")})`;
  return sameCell ? splat : `(v128.load64_lane offset=${offset} 1 ${get("p1")} ${splat})`;
}

/** sum_c yu^c C_abc of one component, as the JavaScript loop writes it for degree pu. */
function alongU(pu, comp, sameCell) {
  const powers = [null, get("yu"), get("u2"), get("u3"), get("u4")];
  let expression = load(0, comp, sameCell);
  for (let k = 1; k <= pu; k++) expression = add(expression, mul(powers[k], load(k, comp, sameCell)));
  return expression;
}

/** The generic degree: Horner from the top coefficient down, pointers $q0 / $q1. */
function alongUHorner(comp, sameCell) {
  const offset = 8 * comp;
  const splat = `(v128.load64_splat offset=${offset} ${get("q0")})`;
  return sameCell ? splat : `(v128.load64_lane offset=${offset} 1 ${get("q1")} ${splat})`;
}

/** The a (s) and b (t) loops of one pair, cells the same or not. */
function pairBody(pu, sameCell) {
  const names = ["x", "y", "z"];
  const step = (pointer, bytes) => set(pointer, `(i32.sub ${get(pointer)} ${bytes})`);
  const lanes = sameCell ? ["0"] : ["0", "1"];
  let row;
  if (pu === "n") {
    // xb = c[q] (q = p + 3 pu); for k = pu - 1 … 0: q -= 3; xb = xb yu + c[q].
    row = `
            ${lanes.map((l) => set(`q${l}`, `(i32.add ${get(`p${l}`)} ${get("topU")})`)).join("\n            ")}
            ${names.map((n, comp) => set(`${n}b`, alongUHorner(comp, sameCell))).join("\n            ")}
            ${set("k", get("pu"))}
            (block $kDone (loop $kLoop
              (br_if $kDone (i32.eqz ${get("k")}))
              ${set("k", `(i32.sub ${get("k")} (i32.const 1))`)}
              ${lanes.map((l) => step(`q${l}`, "(i32.const 24)")).join("\n              ")}
              ${names.map((n, comp) => set(`${n}b`, add(mul(get(`${n}b`), get("yu")), alongUHorner(comp, sameCell)))).join("\n              ")}
              (br $kLoop)))
            ${names.map((n) => set(`${n}a`, add(mul(get(`${n}a`), get("yt")), get(`${n}b`)))).join("\n            ")}`;
  } else {
    row = `
            ${names.map((n, comp) => set(`${n}a`, add(mul(get(`${n}a`), get("yt")), alongU(pu, comp, sameCell)))).join("\n            ")}`;
  }
  return `
        ${lanes.map((l) => set(`pa${l}`, `(i32.add ${get(`base${l}`)} (i32.mul ${get("ps")} ${get("rowT")}))`)).join("\n        ")}
        ${set("a", get("ps"))}
        ${names.map((n) => set(n, ZERO)).join("\n        ")}
        (block $aDone (loop $aLoop
          ${names.map((n) => set(`${n}a`, ZERO)).join("\n          ")}
          ${lanes.map((l) => set(`p${l}`, `(i32.add ${get(`pa${l}`)} (i32.mul ${get("pt")} ${get("rowU")}))`)).join("\n          ")}
          ${set("b", get("pt"))}
          (block $bDone (loop $bLoop${row}
            (br_if $bDone (i32.eqz ${get("b")}))
            ${set("b", `(i32.sub ${get("b")} (i32.const 1))`)}
            ${lanes.map((l) => step(`p${l}`, get("rowU"))).join("\n            ")}
            (br $bLoop)))
          ${names.map((n) => set(n, add(mul(get(n), get("ys")), get(`${n}a`)))).join("\n          ")}
          (br_if $aDone (i32.eqz ${get("a")}))
          ${set("a", `(i32.sub ${get("a")} (i32.const 1))`)}
          ${lanes.map((l) => step(`pa${l}`, get("rowT"))).join("\n          ")}
          (br $aLoop)))`;
}

/** Output: rest + w D, or rest itself where w = 0 (the loop's `continue`), stored per lane. */
function store(type, lanes) {
  const size = type === "f64" ? 8 : 4;
  const names = ["x", "y", "z"];
  const lines = [
    ...names.map((n) =>
      set(
        `o${n}`,
        `(v128.bitselect ${get(`r${n}`)} ${add(get(`r${n}`), mul(get("w"), get(n)))} ${get("wZero")})`,
      ),
    ),
  ];
  for (let lane = 0; lane < lanes; lane++) {
    names.forEach((n, comp) => {
      const value = `(f64x2.extract_lane ${lane} ${get(`o${n}`)})`;
      const offset = size * (3 * lane + comp);
      lines.push(
        type === "f64"
          ? `(f64.store offset=${offset} ${get("o")} ${value})`
          : `(f32.store offset=${offset} ${get("o")} (f32.demote_f64 ${value}))`,
      );
    });
  }
  return lines.join("\n        ");
}

/** Loads of a pair's columns (lanes v, v + 1) or of one vertex in both lanes. */
function columns(pair) {
  const column = (name) => {
    const address = `(i32.add ${get(`c${name}`)} ${get("v8")})`;
    return set(name, pair ? `(v128.load ${address})` : `(v128.load64_splat ${address})`);
  };
  return `${set("v8", `(i32.shl ${get("v")} (i32.const 3))`)}
        ${["ys", "yt", "yu", "w", "rx", "ry", "rz"].map(column).join("\n        ")}
        ${set("u2", mul(get("yu"), get("yu")))}
        ${set("u3", mul(get("u2"), get("yu")))}
        ${set("u4", mul(get("u2"), get("u2")))}
        ${set("wZero", `(f64x2.eq ${get("w")} ${ZERO})`)}
        ${set("base0", `(i32.add ${get("table")} (i32.load (i32.add ${get("cbase")} (i32.shl ${get("v")} (i32.const 2)))))`)}
        ${set(
          "base1",
          pair
            ? `(i32.add ${get("table")} (i32.load offset=4 (i32.add ${get("cbase")} (i32.shl ${get("v")} (i32.const 2)))))`
            : get("base0"),
        )}
        ${set("o", `(i32.add ${get("out")} (i32.mul ${get("v")} (i32.const ${"OUTSTRIDE"})))`)}`;
}

function deformFunction(type, pu) {
  const stride = type === "f64" ? 24 : 12;
  const v128 = [
    "ys",
    "yt",
    "yu",
    "u2",
    "u3",
    "u4",
    "w",
    "wZero",
    "rx",
    "ry",
    "rz",
    "x",
    "y",
    "z",
    "xa",
    "ya",
    "za",
    "xb",
    "yb",
    "zb",
    "ox",
    "oy",
    "oz",
  ];
  const i32 = ["v", "v8", "a", "b", "k", "base0", "base1", "pa0", "pa1", "p0", "p1", "q0", "q1", "o", "topU"];
  const both = () => `
        (if (i32.eq ${get("base0")} ${get("base1")})
          (then${pairBody(pu, true)})
          (else${pairBody(pu, false)}))`;
  return `
  ;; ${type} output, degree ${pu === "n" ? "pu (any, Horner)" : pu} along u.
  (func (export "deform_${type}_u${pu}")
    (param $first i32) (param $last i32) (param $ps i32) (param $pt i32) (param $pu i32)
    (param $rowU i32) (param $rowT i32) (param $table i32)
    (param $cys i32) (param $cyt i32) (param $cyu i32) (param $cw i32)
    (param $crx i32) (param $cry i32) (param $crz i32) (param $cbase i32) (param $out i32)
    ${v128.map((n) => `(local $${n} v128)`).join(" ")}
    ${i32.map((n) => `(local $${n} i32)`).join(" ")}
    ${set("topU", `(i32.mul ${get("pu")} (i32.const 24))`)}
    ${set("v", get("first"))}
    (block $pairsDone (loop $pairs
      (br_if $pairsDone (i32.gt_s (i32.add ${get("v")} (i32.const 2)) ${get("last")}))
        ${columns(true).replaceAll("OUTSTRIDE", stride)}${both()}
        ${store(type, 2)}
      ${set("v", `(i32.add ${get("v")} (i32.const 2))`)}
      (br $pairs)))
    (if (i32.lt_s ${get("v")} ${get("last")})
      (then
        ${columns(false).replaceAll("OUTSTRIDE", stride)}${pairBody(pu, true)}
        ${store(type, 1)})))`;
}

const functions = [];
for (const type of ["f64", "f32"])
  for (const pu of [1, 2, 3, 4, "n"]) functions.push(deformFunction(type, pu));

const wat = `;; Generated by scripts/build-ffd-power-kernel.mjs: do not edit (edit the script and run it).
;; Free-form deformation in piecewise power form (see evaluators/piecewisePowerForm.ts): per
;; vertex, in its span cell's block of coefficient vectors C_abc (xyz f64) at $table + base,
;;   X' = X + w sum_a ys^a (sum_b yt^b (sum_c yu^c C_abc)),   X' = X where w = 0,
;; nested Horner over a (s) and b (t), two vertices per f64x2. Columns (f64, structure of
;; arrays): ys, yt, yu (the coordinates within the span), w, rest x, y, z; base: the cell's
;; byte offset in the table (i32). $rowU, $rowT: bytes of one row along u and of one block row
;; along t.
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
