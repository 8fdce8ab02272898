/** The explain figures and tables shared by the labs: A(u), the inversion trace, vertex paths. */
import { courseTerms } from "@animlab/core";
import { capitalized } from "../../messages.js";

const { arcLength, bisection, linearInterpolation, inbetween } = courseTerms;

export const explain = {
  arcLength: {
    showMarkers: "Show both kinds of markers in the view",
    plotLabel: `${capitalized(arcLength.en)} A against u`,
    section: "A(u) against u, and why equal u steps are not equal distances",
    plotNote:
      "The A(u) plot is in the plots area under the view: the orange dots are equal steps of u, the blue ones equal steps of s; the dashed line is what A would be if u were arc length.",
    viewNote:
      "In the view the orange markers are these equal steps of u; the blue ones are the object at equal time steps, equal steps of s when the speed profile is constant.",
    plotTitle: "A(U) ({{unit}})",
    plotAria: `${capitalized(arcLength.en)} A against U = i + u over {{n}} segments, L = {{L}}`,
    spacing:
      "{{count}} equal steps of u (orange, the view's uniform-u markers) cover between {{shortest}} and {{longest}} of path each (ticks on the A axis); {{count}} equal steps of s (blue) cover {{even}} each, at unequal u (ticks on the u axis). A(u) is not a straight line: its slope is the speed |Q′(u)|, which changes along the curve.",
  },
  inversion: {
    section: "This frame's inversion u = A⁻¹(s)",
    step: "step",
    kinds: {
      start: "start (linear guess)",
      newton: "Newton",
      bisection: bisection.en,
      polish: "last Newton",
      table: "table (Hermite)",
      correction: "Newton correction",
    },
    methods: {
      newton:
        "safeguarded Newton–bisection: u ← u − (A(u) − s) / |Q′(u)| while it stays in the bracket, else the midpoint",
      bisection: `${bisection.en} (the course's method): halve the bracket [lo, hi] until |A(u) − s| is within the tolerance`,
      table:
        "real-time table: the cubic Hermite model of u(s) on the table interval holding s, then one Newton correction",
    },
    method: "{{method}}. Segment {{segment}}, s = {{s}}.",
    atEnd: "s is at an end of the path: u = {{u}} exactly, no iteration.",
    final_one: "{{count}} step: u = {{u}}, |A(u) − s| = {{residual}} {{relation}} tolerance {{tolerance}}.",
    final_other:
      "{{count}} steps: u = {{u}}, |A(u) − s| = {{residual}} {{relation}} tolerance {{tolerance}}.",
  },
  morphPaths: {
    figure: "Vertex paths: linear chords and vector arcs",
    section: "Vertex paths: why linear shrinks a turning shape",
    legendLinear:
      " linear: each vertex on the straight chord from start to end, so a turning edge is cut short in the middle; ",
    legendVector:
      " vector: edge lengths and angles interpolated, the vertices swing round on arcs and the edges keep their length.",
    legendGap: ` closure gap: the vector ${inbetween.en} (grey) chains its n edges from P0; for a closed outline the chain's end misses P0 by this much.`,
    deferred: "Updated when you release the point (a large outline).",
    failed: "No vertex paths: {{message}}",
    sampled: "The paths of {{drawn}} of the {{count}} vertices (one in {{every}}).",
    openOutline: "An open outline has no closure gap: nothing has to meet the start again.",
    at: "t = {{time}}",
    chain: "the chain of {{edges}} edges ends {{gap}} from P0 ({{percent}} % of the perimeter)",
    gapVector: `Vector method at {{at}}: {{chain}}. The intrinsic method removes it by adjusting the edge lengths; ${linearInterpolation.en} has none (its points are interpolated directly).`,
    gapIntrinsic: `Intrinsic method (shown) at {{at}}: its edges are adjusted by least squares so the outline closes, with no gap. Drawn for comparison is the vector method's ${inbetween.en}: {{chain}}.`,
    gapLinear: `Linear method (shown) at {{at}}: its points are interpolated directly, so the outline stays closed, with no gap. Drawn for comparison is the vector method's ${inbetween.en}: {{chain}}.`,
    gapFeature:
      "Feature points + spline (shown) at {{at}}: its feature polygon is interpolated like the vector method, so it can have a gap too. Drawn is the vector method on every point: {{chain}}.",
  },
} as const;
