/** 内置示例场景（examples/*.json）：菜单名和每个示例的标题，按示例 id（不带 .json 的文件名）索引。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { examples as en } from "../en/examples.js";

const { cardinalSpline, controlPoint, tension, keyframe, freeFormDeformation, lattice } = courseTerms;

export const examples: Messages<typeof en> = {
  title: "示例",
  kindMismatch: "{{file}}：kind 为 “{{kind}}”，但文件名表明是 “{{named}}”",
  titles: {
    "ffd-squash-stretch": "挤压与拉伸，用变形器面板设置关键帧",
    "ffd-teapot-squash": "被挤压、拉伸又倾斜的茶壶",
    "ffd-twist-keys": `带关键帧和缓动的扭转，外加一个${lattice.zh}关键帧`,
    "ffd-twisting-rod": `扭转并弯曲的杆（用${freeFormDeformation.zh}设计一段简单动画）`,
    "morph-apple-jar": "苹果变成陶罐（内蕴插值）",
    "morph-arm": "在肘部弯曲的手臂（开放折线，前臂转过 100°）",
    "morph-car": "平移并旋转 40° 的汽车",
    "morph-convex-concave": "凸八边形变为凹的四角星",
    "morph-elephant": "举起鼻子的大象",
    "morph-hand": "张开的手握成拳（课程中的手）",
    "morph-horse": "一步之中的两个马姿：四腿并拢、四腿分开",
    "morph-house-star": "房子变成星形，由五个对应提示引导",
    "morph-pencil-flipped": "掉转方向的铅笔（旋转 180°）",
    "morph-pencil": "旋转 90° 的铅笔",
    "morph-rectangles": "两个矩形：0° 的 200 x 100 变为 60° 的 120 x 160",
    "morph-stool": "倾倒的三腿凳",
    "morph-walk-cycle": `行走的马：四个${keyframe.zh}，平滑时序`,
    "motion-car-road": "蜿蜒道路上的汽车：加速、匀速、减速",
    "motion-flight-3d": "带倾斜转弯的三维飞行回环",
    "motion-path-keys": "每站都停的汽车，后面跟着两个物体",
    "motion-uniform-vs-arclength": "u 的等步长不是相等的距离",
    "motion-velocity-curve": "手绘的距离—时间曲线",
    "path-closed-3d": "闭合的三维路径（马鞍形回环）",
    "path-reference": `经过八个${controlPoint.zh}的${cardinalSpline.zh}（${tension.zh} τ = 0.5）`,
    "path-tension-sweep": `${tension.zh}扫描：τ = 0、0.25、0.5、0.75、1`,
    "path-uneven-centripetal": "间距不均的点：向心 Catmull-Rom",
  },
};
