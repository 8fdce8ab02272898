// Generates the WebAssembly SIMD kernel of the 3 x 3 x 3 Bernstein lattice
// (packages/core/src/ffd/wasm): the readable text (quadraticKernel.wat) and its bytes as a
// TypeScript module (quadraticKernelBinary.ts), compiled from the text by wabt.
//
//   node scripts/build-ffd-kernel.mjs          writes both files
//   node scripts/build-ffd-kernel.mjs --check  exits 1 if either is not what this script writes
//
// The kernel evaluates the same nested Horner expression as FreeFormDeformation's JavaScript
// loop (deformQuadratic), operation for operation and in the same association, so its results
// are bit-for-bit the JavaScript ones (WebAssembly's f64 arithmetic is IEEE 754 binary64 with
// round-to-nearest-even, like JavaScript's, and has no fused multiply-add). Four vertices per
// iteration (two f64x2 pairs sharing each coefficient load), then a pair, then a scalar f64
// copy of the same expression for an odd last vertex.
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import wabtInit from "wabt";

const here = dirname(fileURLToPath(import.meta.url));
const outDir = join(here, "../packages/core/src/ffd/wasm");
const watPath = join(outDir, "quadraticKernel.wat");
const binaryPath = join(outDir, "quadraticKernelBinary.ts");

/** Index of the coefficient of s^a t^b u^c, component comp, as powerCoefficients lays them out. */
const coefficient = (a, b, c, comp) => ((a * 3 + b) * 3 + c) * 3 + comp;

/** Scratch bytes after the 81 coefficients: the nine D_a of a vertex pair (v128 each). */
const SCRATCH = 688;
/**
 * Where a call leaves the bounds of the positions it wrote: six v128 (min x, y, z, max x, y, z;
 * one per lane, even and odd vertices), grown as `v < min ? v : min` (f64x2.pmin), as the
 * studio's JavaScript bounds pass grows them. Read by quadraticKernel.ts.
 */
const BOUNDS = 832;

/** The expression of one lane type: f64x2 (two vertices) or f64 (one). */
function expressions(type) {
  const simd = type === "f64x2";
  const add = (x, y) => `(${type}.add ${x} ${y})`;
  const mul = (x, y) => `(${type}.mul ${x} ${y})`;
  const load = (index) =>
    simd
      ? `(v128.load64_splat offset=${8 * index} (i32.const 0))`
      : `(f64.load offset=${8 * index} (i32.const 0))`;
  // c_ab0 + u (c_ab1 + u c_ab2)
  const alongU = (a, b, comp) =>
    add(
      load(coefficient(a, b, 0, comp)),
      mul(
        "(local.get $u)",
        add(load(coefficient(a, b, 1, comp)), mul("(local.get $u)", load(coefficient(a, b, 2, comp)))),
      ),
    );
  // D_a = U_a0 + t (U_a1 + t U_a2)
  const alongT = (a, comp) =>
    add(
      alongU(a, 0, comp),
      mul("(local.get $t)", add(alongU(a, 1, comp), mul("(local.get $t)", alongU(a, 2, comp)))),
    );
  // The pair path stores D_a (9 coefficients each) to a scratch slot before reading the next
  // ones: memory operations keep their order, so at most 9 coefficients and a few sums are live
  // at once and nothing is spilled (with all 81 read first, V8 spilled each of them).
  const stage = (a, comp) =>
    `(v128.store offset=${SCRATCH + 16 * (3 * comp + a)} (i32.const 0) ${alongT(a, comp)})`;
  const staged = (a, comp) => `(v128.load offset=${SCRATCH + 16 * (3 * comp + a)} (i32.const 0))`;
  const stagedDisplaced = (rest, comp) =>
    add(
      rest,
      mul(
        "(local.get $w)",
        add(
          staged(0, comp),
          mul("(local.get $s)", add(staged(1, comp), mul("(local.get $s)", staged(2, comp)))),
        ),
      ),
    );
  // X' = X + w (D_0 + s (D_1 + s D_2))
  const displaced = (rest, comp) =>
    add(
      rest,
      mul(
        "(local.get $w)",
        add(
          alongT(0, comp),
          mul("(local.get $s)", add(alongT(1, comp), mul("(local.get $s)", alongT(2, comp)))),
        ),
      ),
    );
  return { displaced, stage, stagedDisplaced, alongT };
}

/** One exported function: vertices [first, last) into f64 or f32 interleaved xyz at $out. */
function deformFunction(output) {
  const pair = expressions("f64x2");
  const single = expressions("f64");
  const f32 = output === "f32";
  const size = f32 ? 4 : 8;
  const lanes = (base) => `(i32.add (local.get ${base}) (i32.shl (local.get $v) (i32.const 3)))`;
  const pairLoad = (base) => `(v128.load ${lanes(base)})`;
  const singleLoad = (base) => `(f64.load ${lanes(base)})`;
  const outAt = `(i32.add (local.get $out) (i32.mul (local.get $v) (i32.const ${3 * size})))`;
  const storePair = f32
    ? `
      ;; (x0 x1 0 0), (y0 y1 0 0), (z0 z1 0 0) as f32 -> x0 y0 z0 x1 | y1 z1
      (local.set $xy (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23
        (f32x4.demote_f64x2_zero (local.get $x)) (f32x4.demote_f64x2_zero (local.get $y))))
      (local.set $zf (f32x4.demote_f64x2_zero (local.get $z)))
      (local.set $a ${outAt})
      (v128.store (local.get $a) (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 8 9 10 11 (local.get $xy) (local.get $zf)))
      (v128.store64_lane offset=16 0 (local.get $a) (i8x16.shuffle 12 13 14 15 20 21 22 23 0 1 2 3 0 1 2 3 (local.get $xy) (local.get $zf)))`
    : `
      ;; (x0 x1), (y0 y1), (z0 z1) -> x0 y0 z0 x1 y1 z1
      (local.set $a ${outAt})
      (v128.store64_lane 0 (local.get $a) (local.get $x))
      (v128.store64_lane offset=8 0 (local.get $a) (local.get $y))
      (v128.store64_lane offset=16 0 (local.get $a) (local.get $z))
      (v128.store64_lane offset=24 1 (local.get $a) (local.get $x))
      (v128.store64_lane offset=32 1 (local.get $a) (local.get $y))
      (v128.store64_lane offset=40 1 (local.get $a) (local.get $z))`;
  const storeSingle = (offset, value) =>
    f32
      ? `(f32.store offset=${offset * 4} (local.get $a) (f32.demote_f64 ${value}))`
      : `(f64.store offset=${offset * 8} (local.get $a) ${value})`;
  return `
  ;; Vertices [first, last): binding columns (f64, structure of arrays: clamped s, t, u, the
  ;; outside weight w, rest x, y, z) at the given addresses; deformed xyz (${output}) at $out.
  (func (export "deform_${output}")
    (param $first i32) (param $last i32)
    (param $sBase i32) (param $tBase i32) (param $uBase i32) (param $wBase i32)
    (param $xBase i32) (param $yBase i32) (param $zBase i32) (param $out i32)
    (local $v i32) (local $a i32)
    (local $s v128) (local $t v128) (local $u v128) (local $w v128)
    (local $x v128) (local $y v128) (local $z v128) (local $xy v128) (local $zf v128)
    (local $ss f64) (local $ts f64) (local $us f64) (local $ws f64)
    (local $v2 i32) (local $sB v128) (local $tB v128) (local $uB v128) (local $wB v128)
    ${Array.from({ length: 9 }, (_, k) => `(local $k${k} v128)`).join(" ")}
    (local $lo0 v128) (local $lo1 v128) (local $lo2 v128) (local $hi0 v128) (local $hi1 v128) (local $hi2 v128)
    (local.set $lo0 (f64x2.splat (f64.const inf)))
    (local.set $lo1 (f64x2.splat (f64.const inf)))
    (local.set $lo2 (f64x2.splat (f64.const inf)))
    (local.set $hi0 (f64x2.splat (f64.const -inf)))
    (local.set $hi1 (f64x2.splat (f64.const -inf)))
    (local.set $hi2 (f64x2.splat (f64.const -inf)))
    (local.set $v (local.get $first))
    ${quadLoop(pair, pairLoad, storePair)}
    (block $pairsDone
      (loop $pairs
        (br_if $pairsDone (i32.gt_s (i32.add (local.get $v) (i32.const 2)) (local.get $last)))
        (local.set $s ${pairLoad("$sBase")})
        (local.set $t ${pairLoad("$tBase")})
        (local.set $u ${pairLoad("$uBase")})
        (local.set $w ${pairLoad("$wBase")})
        ${[0, 1, 2].map((comp) => [0, 1, 2].map((a) => pair.stage(a, comp)).join("\n        ")).join("\n        ")}
        (local.set $x ${pair.stagedDisplaced(pairLoad("$xBase"), 0)})
        (local.set $y ${pair.stagedDisplaced(pairLoad("$yBase"), 1)})
        (local.set $z ${pair.stagedDisplaced(pairLoad("$zBase"), 2)})${storePair}${GROW}
        (local.set $v (i32.add (local.get $v) (i32.const 2)))
        (br $pairs)))
    (if (i32.lt_s (local.get $v) (local.get $last))
      (then
        (local.set $ss ${singleLoad("$sBase")})
        (local.set $ts ${singleLoad("$tBase")})
        (local.set $us ${singleLoad("$uBase")})
        (local.set $ws ${singleLoad("$wBase")})
        (local.set $a ${outAt})
        (local.set $x (f64x2.splat ${scalarNames(single.displaced(singleLoad("$xBase"), 0))}))
        (local.set $y (f64x2.splat ${scalarNames(single.displaced(singleLoad("$yBase"), 1))}))
        (local.set $z (f64x2.splat ${scalarNames(single.displaced(singleLoad("$zBase"), 2))}))
        ${storeSingle(0, "(f64x2.extract_lane 0 (local.get $x))")}
        ${storeSingle(1, "(f64x2.extract_lane 0 (local.get $y))")}
        ${storeSingle(2, "(f64x2.extract_lane 0 (local.get $z))")}${GROW}))
    ${["lo0", "lo1", "lo2", "hi0", "hi1", "hi2"].map((name, i) => `(v128.store offset=${BOUNDS + 16 * i} (i32.const 0) (local.get $${name}))`).join("\n    ")})`;
}

/** Scratch for the second pair of the four-vertex loop (nine v128 after BOUNDS). */
const SCRATCH_B = 1024;
/**
 * The four-vertex loop: pairs A (vertices v, v + 1) and B (v + 2, v + 3). For each D_a its nine
 * coefficients are splatted into locals $k0..$k8 once and used by both pairs, so a vertex
 * costs half the coefficient loads (measured 15-25 % less time than pairs alone); 9 + 4 live
 * registers still fit, nothing is spilled. Pair B's code is pair A's with its own locals
 * ($v2, $sB, $tB, $uB, $wB) and scratch slots.
 */
function quadLoop(pair, pairLoad, storePair) {
  const stages = [];
  for (const comp of [0, 1, 2])
    for (const a of [0, 1, 2]) {
      const sets = [];
      const map = {};
      for (let b = 0; b < 3; b++)
        for (let k = 0; k < 3; k++) {
          const idx = coefficient(a, b, k, comp);
          map[8 * idx] = 3 * b + k;
          sets.push(`(local.set $k${3 * b + k} (v128.load64_splat offset=${8 * idx} (i32.const 0)))`);
        }
      const expr = pair
        .alongT(a, comp)
        .replace(
          /\(v128\.load64_splat offset=(\d+) \(i32\.const 0\)\)/g,
          (_, off) => `(local.get $k${map[off]})`,
        );
      const exprB = expr
        .replace(/\(local\.get \$u\)/g, "(local.get $uB)")
        .replace(/\(local\.get \$t\)/g, "(local.get $tB)");
      stages.push(sets.join("\n        "));
      stages.push(`(v128.store offset=${SCRATCH + 16 * (3 * comp + a)} (i32.const 0) ${expr})`);
      stages.push(`(v128.store offset=${SCRATCH_B + 16 * (3 * comp + a)} (i32.const 0) ${exprB})`);
    }
  const toB = (text) =>
    text
      .replace(/\(local\.get \$v\)/g, "(local.get $v2)")
      .replace(/\(local\.get \$s\)/g, "(local.get $sB)")
      .replace(/\(local\.get \$w\)/g, "(local.get $wB)")
      .replace(/offset=(\d+) \(i32\.const 0\)\)/g, (m, off) => {
        const o = Number(off);
        return o >= SCRATCH && o < SCRATCH + 144 ? `offset=${o - SCRATCH + SCRATCH_B} (i32.const 0))` : m;
      });
  const finishA = `(local.set $x ${pair.stagedDisplaced(pairLoad("$xBase"), 0)})
        (local.set $y ${pair.stagedDisplaced(pairLoad("$yBase"), 1)})
        (local.set $z ${pair.stagedDisplaced(pairLoad("$zBase"), 2)})${storePair}${GROW}`;
  return `(block $quadsDone
      (loop $quads
        (br_if $quadsDone (i32.gt_s (i32.add (local.get $v) (i32.const 4)) (local.get $last)))
        (local.set $v2 (i32.add (local.get $v) (i32.const 2)))
        (local.set $s ${pairLoad("$sBase")})
        (local.set $t ${pairLoad("$tBase")})
        (local.set $u ${pairLoad("$uBase")})
        (local.set $w ${pairLoad("$wBase")})
        (local.set $sB ${toB(pairLoad("$sBase"))})
        (local.set $tB ${toB(pairLoad("$tBase"))})
        (local.set $uB ${toB(pairLoad("$uBase"))})
        (local.set $wB ${toB(pairLoad("$wBase"))})
        ${stages.join("\n        ")}
        ${finishA}
        ${toB(finishA)}
        (local.set $v (i32.add (local.get $v) (i32.const 4)))
        (br $quads)))`;
}

/** Grows the bounds by the pair (or the splatted single vertex) in $x, $y, $z. */
const GROW = `
        (local.set $lo0 (f64x2.pmin (local.get $lo0) (local.get $x)))
        (local.set $lo1 (f64x2.pmin (local.get $lo1) (local.get $y)))
        (local.set $lo2 (f64x2.pmin (local.get $lo2) (local.get $z)))
        (local.set $hi0 (f64x2.pmax (local.get $hi0) (local.get $x)))
        (local.set $hi1 (f64x2.pmax (local.get $hi1) (local.get $y)))
        (local.set $hi2 (f64x2.pmax (local.get $hi2) (local.get $z)))`;

/** The scalar tail reads the f64 locals $ss, $ts, $us, $ws. */
function scalarNames(expression) {
  return expression.replace(/\(local\.get \$([stuw])\)/g, "(local.get $$$1s)");
}

const wat = `;; Generated by scripts/build-ffd-kernel.mjs: do not edit (edit the script and run it).
;; Free-form deformation of a 3 x 3 x 3 Bernstein lattice in power form (see
;; FreeFormDeformation.deformQuadratic): per vertex
;;   X' = X + w (D_0 + s (D_1 + s D_2)),  D_a = U_a0 + t (U_a1 + t U_a2),
;;   U_ab = c_ab0 + u (c_ab1 + u c_ab2),
;; the 27 coefficient vectors c (81 f64, xyz per coefficient, from powerCoefficients) at address 0.
(module
  (import "env" "memory" (memory 1))${deformFunction("f64")}${deformFunction("f32")})
`;

async function compile() {
  const wabt = await wabtInit();
  const module = wabt.parseWat("quadraticKernel.wat", wat, { simd: true });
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
  return `// Generated by scripts/build-ffd-kernel.mjs from quadraticKernel.wat: do not edit.
/** The WebAssembly binary of quadraticKernel.wat (${bytes.length} bytes). */
export const QUADRATIC_KERNEL_WASM = new Uint8Array([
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
    console.error(`${path} is not what scripts/build-ffd-kernel.mjs writes; run it`);
  process.exit(stale.length ? 1 : 0);
}
for (const [path, text] of files) writeFileSync(path, text);
console.log(`wrote ${watPath} and ${binaryPath} (${bytes.length} bytes of WebAssembly)`);
