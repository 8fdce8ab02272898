/**
 * The shipped example scenes (examples/*.json): the menu's name and each example's title, keyed
 * by its id (the file name without `.json`). The English titles are the files' own `title`
 * (test/i18nExamples.test.ts keeps them equal); the studio shows an example's title from here,
 * so a 简体中文 studio names it in Chinese in the Examples menu and in the message that it opened.
 */
export const examples = {
  title: "Examples",
  /** An example file whose scene is of another kind than its name says (examples.ts). */
  kindMismatch: '{{file}}: kind is "{{kind}}", but the file name says "{{named}}"',
  titles: {
    "ffd-squash-stretch": "Squash and stretch, keyed with the Deformers panel",
    "ffd-teapot-squash": "A teapot that squashes, stretches and leans",
    "ffd-twist-keys": "A twist with keys and eases, and a lattice key",
    "ffd-twisting-rod": "A rod that twists and bends (design a simple animation with FFD)",
    "morph-apple-jar": "An apple turning into a pottery jar (intrinsic interpolation)",
    "morph-arm": "An arm bending at the elbow (open polyline, forearm turned 100°)",
    "morph-car": "A car moved and rotated by 40°",
    "morph-convex-concave": "A convex octagon to a concave four-pointed star",
    "morph-elephant": "An elephant raising its trunk",
    "morph-hand": "An open hand closing into a fist (the course's hand)",
    "morph-horse": "A horse in two poses of a stride: legs together, legs apart",
    "morph-house-star": "A house into a star, steered by five correspondence hints",
    "morph-pencil-flipped": "A pencil turned to face the opposite way (rotated 180°)",
    "morph-pencil": "A pencil rotated by 90°",
    "morph-rectangles": "Two rectangles: 200 x 100 at 0° to 120 x 160 at 60°",
    "morph-stool": "A three-legged stool tipping over",
    "morph-walk-cycle": "A walking horse: four keyframes, smooth timing",
    "motion-car-road": "A car on a winding road: accelerate, cruise, decelerate",
    "motion-flight-3d": "A 3D flight loop with banking",
    "motion-path-keys": "A car that stops at every station, two more objects behind it",
    "motion-uniform-vs-arclength": "Equal u steps are not equal distances",
    "motion-velocity-curve": "A drawn distance-time curve",
    "path-closed-3d": "Closed 3D path (a saddle loop)",
    "path-reference": "Cardinal spline through eight control points (tau = 0.5)",
    "path-tension-sweep": "Tension sweep: tau = 0, 0.25, 0.5, 0.75, 1",
    "path-uneven-centripetal": "Unevenly spaced points: centripetal Catmull-Rom",
  },
};
