/** 各实验共用的讲解图和表：A(u)、求逆过程、顶点轨迹。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { explain as en } from "../en/explain.js";

const { arcLength, bisection, linearInterpolation, vectorInterpolation, inbetween, vertex, featurePoint } =
  courseTerms;

export const explain: Messages<typeof en> = {
  arcLength: {
    showMarkers: "在视图中显示两种标记",
    plotLabel: `${arcLength.zh} A 随 u 的变化`,
    section: "A(u) 随 u 的变化，以及为什么 u 的等步长不是等距离",
    plotNote:
      "A(u) 曲线图在视图下方的曲线图区域：橙色点是 u 的等步长，蓝色点是 s 的等步长；虚线是 u 若就是弧长时 A 的样子。",
    viewNote:
      "视图中的橙色标记就是 u 的这些等步长；蓝色标记是等时间步长处的物体，速度规律为匀速时就是 s 的等步长。",
    plotTitle: "A(U)（{{unit}}）",
    plotAria: `${arcLength.zh} A 随 U = i + u 的变化，共 {{n}} 段，L = {{L}}`,
    spacing:
      "u 的 {{count}} 个等步长（橙色，即视图中的等 u 标记）每步走过的路径在 {{shortest}} 到 {{longest}} 之间（A 轴上的刻度）；s 的 {{count}} 个等步长（蓝色）每步走 {{even}}，对应的 u 并不均匀（u 轴上的刻度）。A(u) 不是直线：它的斜率是速率 |Q′(u)|，沿曲线变化。",
  },
  inversion: {
    section: "本帧的求逆 u = A⁻¹(s)",
    step: "步骤",
    kinds: {
      start: "起点（线性估计）",
      newton: "牛顿",
      bisection: bisection.zh,
      polish: "最后一步牛顿",
      table: "查表（Hermite）",
      correction: "牛顿修正",
    },
    methods: {
      newton: "带保护的牛顿-二分法：在区间内时 u ← u − (A(u) − s) / |Q′(u)|，否则取中点",
      bisection: `${bisection.zh}（课程的方法）：把区间 [lo, hi] 对半分，直到 |A(u) − s| 在容差之内`,
      table: "实时查表：在包含 s 的表区间上用 u(s) 的三次 Hermite 模型，再做一步牛顿修正",
    },
    method: "{{method}}。曲线段 {{segment}}，s = {{s}}。",
    atEnd: "s 在路径的端点：u = {{u}}，精确，无需迭代。",
    final_one: "{{count}} 步：u = {{u}}，|A(u) − s| = {{residual}} {{relation}} 容差 {{tolerance}}。",
    final_other: "{{count}} 步：u = {{u}}，|A(u) − s| = {{residual}} {{relation}} 容差 {{tolerance}}。",
  },
  morphPaths: {
    figure: `${vertex.zh}轨迹：${linearInterpolation.zh}的弦与${vectorInterpolation.zh}的弧`,
    section: `${vertex.zh}轨迹：为什么${linearInterpolation.zh}会让转动的形状缩小`,
    legendLinear: `${linearInterpolation.zh}：每个${vertex.zh}沿从起点到终点的直弦移动，所以转动的边在中间被缩短；`,
    legendVector: `${vectorInterpolation.zh}：对边长和角度插值，${vertex.zh}沿圆弧转动，边保持长度。`,
    legendGap: `闭合缺口：矢量法的${inbetween.zh}（灰色）从 P0 起依次连接 n 条边；对闭合轮廓，链的终点与 P0 相差这么多。`,
    deferred: "松开点时更新（轮廓较大）。",
    failed: `没有${vertex.zh}轨迹：{{message}}`,
    sampled: `画出了 {{count}} 个${vertex.zh}中 {{drawn}} 个的轨迹（每 {{every}} 个取一个）。`,
    openOutline: "开放轮廓没有闭合缺口：不需要回到起点。",
    at: "t = {{time}}",
    chain: "{{edges}} 条边组成的链终止于距 P0 {{gap}} 处（周长的 {{percent}} %）",
    gapVector: `${vectorInterpolation.zh}，{{at}}：{{chain}}。内蕴方法通过调整边长消除它；${linearInterpolation.zh}没有缺口（点直接插值）。`,
    gapIntrinsic: `内蕴方法（当前显示），{{at}}：用最小二乘调整边长使轮廓闭合，没有缺口。作为比较画出的是矢量法的${inbetween.zh}：{{chain}}。`,
    gapLinear: `${linearInterpolation.zh}（当前显示），{{at}}：点直接插值，轮廓保持闭合，没有缺口。作为比较画出的是矢量法的${inbetween.zh}：{{chain}}。`,
    gapFeature: `${featurePoint.zh} + 样条（当前显示），{{at}}：${featurePoint.zh}多边形像矢量法一样插值，所以也可能有缺口。画出的是对所有点用矢量法：{{chain}}。`,
  },
};
