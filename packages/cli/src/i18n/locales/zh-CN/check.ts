import type { Messages } from "../../messages.js";
import type * as en from "../en/index.js";

/** `animlab check` 的报告（简体中文）。诊断以其代码和简短名称给出，其后保留 core 的英文说明。 */
export const check: Messages<typeof en.check> = {
  headline:
    "检查 {{kind}} {{source}}：在容差 {{tolerance}} 下{{verdict}}（期望 {{expected, number}} 项，实得 {{got, number}} 项，最大误差 {{maxError}}）",
  pass: "通过",
  fail: "未通过",
  firstMismatch: "第一处不符：{{label}}",
  expected: "  期望 {{values}}",
  got: "  实得 {{values}}",
  offBy: "{{line}}（相差 {{error}}）",
  diagnosisHeading: "诊断：",
  diagnosisItem: "  - {{code}}（$t(check:diagnosis.{{code}})）：{{message}}",
  diagnosisNone: "诊断：常见的错误原因都不能重现这些数字",
  note: "注：{{note}}",
  none: "（无）",
  manyValues: "[{{first}}, … 共 {{count, number}} 个数]",
  overlayTitle: "animlab 检查 {{kind}}：参考结果与输出",
  diagnosis: {
    "last-point-missing": "漏掉了最后一个点",
    "read-past-array": "越过$t(terms:controlPoint)数组读取",
    "tension-convention": "$t(terms:tension)的约定不同",
    "phantom-reflected": "虚拟端点用了反射",
    "frame-times": "$t(terms:inbetween)的时刻不同",
    "degrees-radians": "角度与弧度混用",
    "angle-not-unwrapped": "角度未展开",
    "cross-product-order": "叉积顺序错误",
    "bisection-early": "$t(terms:bisection)过早停止",
  },
};
