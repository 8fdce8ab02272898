/**
 * The vertices and triangles of an OBJ file's text in double precision (three.js's OBJLoader
 * reads into float32): every `v x y z` line in order (its first three numbers, correctly
 * rounded by Number), every `f` line fanned into triangles (a, b_i, b_(i+1)) as OBJLoader does,
 * from the vertex part of each corner (`v`, `v/t`, `v/t/n`, `v//n`; negative = counted back from
 * the last vertex so far). Lines, points, groups, materials and texture coordinates are ignored.
 * The text must have passed checkObjText (meshFileChecks.ts), which names bad lines.
 */
export function objVerticesAndTriangles(text: string): { positions: Float64Array; indices: Uint32Array } {
  const positions: number[] = [];
  const indices: number[] = [];
  const corners: number[] = [];
  for (const raw of text.split("\n")) {
    const tokens = raw.trim().split(/\s+/);
    if (tokens[0] === "v") {
      positions.push(Number(tokens[1]), Number(tokens[2]), Number(tokens[3]));
    } else if (tokens[0] === "f") {
      const count = positions.length / 3;
      corners.length = 0;
      for (let k = 1; k < tokens.length; k++) {
        if (tokens[k] === "") continue;
        const index = Number(tokens[k]!.split("/")[0]);
        corners.push(index < 0 ? count + index : index - 1);
      }
      for (let j = 1; j + 1 < corners.length; j++) indices.push(corners[0]!, corners[j]!, corners[j + 1]!);
    }
  }
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) };
}
