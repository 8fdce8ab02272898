/** “导出动画”对话框：字段、摘要、进度和消息；编码器的错误。 */
import { courseTerms } from "@animlab/core";
import type { Messages } from "../../messages.js";
import type { exportDialog as en } from "../en/export.js";

const { keyframe, tension } = courseTerms;

export const exportDialog: Messages<typeof en> = {
  title: "导出动画",
  animation: "动画",
  format: "格式",
  fps: "每秒帧数",
  duration: "时长（秒）",
  size: "尺寸（像素）",
  width: "宽度（像素）",
  height: "高度（像素）",
  loop: "循环",
  loopHint: "循环：省略最后一帧；GIF 无限重复",
  export: "导出",
  close: "关闭",
  cancel: "取消",
  animations: {
    tension: `${tension.zh} τ 扫描（0 → 1）`,
    motion: "运动（物体沿路径运动）",
    morph: `变形（${keyframe.zh}到${keyframe.zh}）`,
  },
  formats: {
    gif: "GIF",
    webm: "WebM（VP9）",
    mp4: "MP4（H.264）",
    avi: "AVI（Motion JPEG）",
    "png-zip": "PNG 序列（.zip）",
    svg: "SVG 动画（SMIL）",
  },
  noAnimation: "{{kind}}场景还没有可导出的动画。",
  newScene: "新",
  summary_one: "{{count}} 帧 · {{width}} × {{height}} 像素 · {{duration}} 秒，{{fps}} 帧/秒",
  summary_other: "{{count}} 帧 · {{width}} × {{height}} 像素 · {{duration}} 秒，{{fps}} 帧/秒",
  gifWarning:
    "GIF 播放器会把短于 20 毫秒的帧（{{fps}} 帧/秒）显示为约 100 毫秒；GIF 请用最多 50 帧/秒，或改用视频格式",
  withWarning: "{{summary}}。{{warning}}",
  exporting: "正在导出 {{name}}…",
  progress: "{{done}} / {{total}} 帧",
  progressLeft: "{{done}} / {{total}} 帧 · {{left}}",
  exported_one: "已导出 {{name}}（{{count}} 帧，{{width}} × {{height}} 像素）",
  exported_other: "已导出 {{name}}（{{count}} 帧，{{width}} × {{height}} 像素）",
  cancelled: "已取消导出：没有下载任何文件。",
  failed: "导出失败：{{message}}",
  timeLeft: {
    lessThanSecond: "剩余不到 1 秒",
    seconds: "约剩 {{seconds}} 秒",
    minutes: "约剩 {{minutes}} 分钟",
    minutesSeconds: "约剩 {{minutes}} 分 {{seconds}} 秒",
  },
  errors: {
    unknownFormat: "未知的动画格式 {{id}}",
    aviFps: "fps 必须是正数；得到的是 {{fps}}",
    aviSize: "{{field}} 必须是 [1, 65535] 之间的整数像素；得到的是 {{value}}",
    aviNotJpeg: "第 {{index}} 帧不是 JPEG 图像（没有 FF D8 起始标记）",
    aviTooLarge: "AVI 将超过 RIFF 的 4 GiB 上限：请导出更少或更小的帧",
    aviLayout: "AVI 布局错误：写入了 {{total}} 字节中的 {{at}} 字节",
    animatedSvgKind: "SVG 动画只能显示变形或运动；这是{{kind}}场景",
    noJpeg: "画布没有生成 JPEG",
    aviCancelled: "AVI 导出已取消",
    noPng: "画布没有生成 PNG",
    noCanvas: "此浏览器不提供 2D 画布",
    noWebCodecs: "{{name}} 不可用：此浏览器没有 WebCodecs VideoEncoder。请改为导出 GIF 或 PNG 帧。",
    evenSize: "{{name}} 要求宽度和高度为偶数；{{width}} × {{height}} 不是。",
    codecUnsupported:
      "{{name}} 不可用：此浏览器的 VideoEncoder 不支持 {{width}} × {{height}}、{{fps}} 帧/秒的 {{codec}}。",
    noMuxerFile: "{{name}} 封装器没有生成文件",
  },
};
