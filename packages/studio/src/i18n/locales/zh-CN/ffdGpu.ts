/** 自由变形实验的 GPU 变形路径：由哪条路径变形模型以及原因。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { ffdGpu as en } from "../en/ffdGpu.js";

// The course's words: 网格 (the lattice), 顶点, 控制点; the mesh is 模型 (as in the FFD lab's catalog).
const { lattice, vertex, controlPoint } = courseTerms;

export const ffdGpu: Messages<typeof en> = {
  title: "GPU 变形",
  path: "由 {{path}} 变形：{{reason}}",
  paths: { cpu: "CPU", gpu: "GPU" },
  bases: { bernstein: "Bernstein 多项式", bspline: "B 样条" },
  reasons: {
    belowThreshold: `{{vertices}} 个${vertex.zh}，低于 GPU 阈值 {{threshold}}`,
    aboveThreshold: `{{vertices}} 个${vertex.zh}，达到 GPU 阈值 {{threshold}}`,
    latticeTooLarge: `{{points}} 个${controlPoint.zh}的 {{basis}}${lattice.zh}：实测在${vertex.zh}着色器中比在 CPU 上慢（GPU 只处理至多 {{max}} 个${controlPoint.zh}的 Bernstein ${lattice.zh}）`,
    noWebgl2: `此浏览器没有为视图提供 WebGL2，${vertex.zh}着色器无法变形模型`,
    shaderFailed: `变形用的${vertex.zh}着色器在此 GPU 上编译失败`,
    forcedCpu: `由测试指定（{{vertices}} 个${vertex.zh}）`,
    forcedGpu: `由测试指定（{{vertices}} 个${vertex.zh}）`,
  },
  gpuStep: `上一步：{{upload}} 毫秒把${lattice.zh}送到 GPU（由${vertex.zh}着色器变形模型）`,
  catchUp: `供拾取与导出的 CPU ${vertex.zh}位置：画面静止后用时 {{ms}} 毫秒`,
  catchUpPending: `供拾取与导出的 CPU ${vertex.zh}位置：待画面静止后计算`,
};
