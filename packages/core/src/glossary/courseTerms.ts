/**
 * The course's own terms, as the course guide (`计算机动画实验指导书`, shared/seed) writes them,
 * with the English words animlab uses for the same idea. Both languages' catalogs (the studio's
 * and the CLI's) take these terms from here, so a term is translated once and the same way
 * everywhere: the studio's labels, the CLI's messages, figure captions and the report skeleton.
 *
 * Ground floor: plain data, no imports.
 */

/** One term of the course: its key, its English and Chinese words, and its symbol if any. */
export interface CourseTerm {
  /** English word(s) as animlab's English text uses them (sentence case). */
  readonly en: string;
  /** 简体中文, as the course guide writes it. */
  readonly zh: string;
  /** The symbol the guide uses for it, when it has one. */
  readonly symbol?: string;
}

/**
 * The course's terms by key: each with its English words, its 简体中文 as the guide writes it, and
 * its symbol where the guide gives one (τ, u, A(u), P_ijk, …).
 */
export const courseTerms = {
  // Path curves (路径控制曲线, guide §2.1, §3.1)
  pathCurve: { en: "path curve", zh: "路径控制曲线" },
  spline: { en: "spline", zh: "样条曲线" },
  cardinalSpline: { en: "Cardinal spline", zh: "Cardinal 样条曲线" },
  controlPoint: { en: "control point", zh: "控制点" },
  tension: { en: "tension", zh: "张力参数", symbol: "τ" },
  grain: { en: "grain", zh: "粒度" },
  interpolationVariable: { en: "interpolation variable", zh: "插值变量", symbol: "u" },
  // Keyframe shape interpolation (关键帧动画系统, guide §2.2, §3.2)
  keyframe: { en: "keyframe", zh: "关键帧" },
  inbetween: { en: "in-between", zh: "中间帧" },
  linearInterpolation: { en: "linear interpolation", zh: "线性插值" },
  vectorInterpolation: { en: "vector interpolation", zh: "矢量线性插值" },
  featurePoint: { en: "feature point", zh: "特征点" },
  featurePointInterpolation: { en: "feature-point interpolation", zh: "特征点插值" },
  initialShape: { en: "initial shape", zh: "初始形状" },
  finalShape: { en: "final shape", zh: "终止形状" },
  intermediateShape: { en: "intermediate shape", zh: "中间形状" },
  edgeLength: { en: "edge length", zh: "长度" },
  edgeAngle: { en: "angle", zh: "角度" },
  pen: { en: "pen", zh: "画笔" },
  brush: { en: "brush", zh: "画刷" },
  // Free-form deformation (自由变形, guide §2.3, §3.3)
  freeFormDeformation: { en: "free-form deformation", zh: "自由变形", symbol: "FFD" },
  lattice: { en: "lattice", zh: "网格" },
  latticeControlPoint: { en: "lattice control point", zh: "网格控制点", symbol: "P_ijk" },
  localCoordinates: { en: "local coordinates", zh: "局部坐标", symbol: "(s, t, u)" },
  vertex: { en: "vertex", zh: "顶点" },
  // Arc-length parameterization (弧长参数化, guide §2.4, §3.4)
  arcLengthParameterization: { en: "arc-length parameterization", zh: "弧长参数化" },
  arcLength: { en: "arc length", zh: "弧长", symbol: "s" },
  arcLengthFunction: { en: "arc-length function", zh: "弧长函数", symbol: "A(u)" },
  velocityCurve: { en: "velocity curve", zh: "速度曲线", symbol: "V(u)" },
  bisection: { en: "bisection", zh: "二分查找法" },
  numericalIntegration: { en: "numerical integration", zh: "数值积分" },
  // The report (guide §4)
  report: { en: "lab report", zh: "实验报告" },
  sourceFiles: { en: "source files", zh: "源代码文件" },
} as const satisfies Record<string, CourseTerm>;

/** The key of one course term. */
export type CourseTermKey = keyof typeof courseTerms;

/** A language animlab speaks. */
export type Language = "en" | "zh-CN";

/** The term `key` in `language`. */
export function courseTerm(key: CourseTermKey, language: Language): string {
  const term: CourseTerm = courseTerms[key];
  return language === "zh-CN" ? term.zh : term.en;
}
