import { parentPort, workerData } from "node:worker_threads";
import { t } from "../i18n/index.js";
import { checkText, type PreparedCheck, prepareCheck, readOutputFile } from "./checkInput.js";
import { csvRow } from "./formatReport.js";

/**
 * A worker of `animlab check --submissions`: loads the scene once (workerData: CheckSettings),
 * then answers each message { index, file } with { index, row, pass } (the CSV row; an unreadable
 * or malformed file is an "error" row, not a crash).
 */
const port = parentPort;
if (port === null) throw new Error("checkWorker.js runs as a worker thread of animlab check");
let prepared: PreparedCheck | null = null;
let setupError: string | null = null;
try {
  prepared = prepareCheck(workerData);
} catch (error) {
  setupError = (error as Error).message;
}
port.on("message", (message: { index: number; file: string; name: string } | null) => {
  if (message === null) {
    port.close();
    return;
  }
  const { index, file, name } = message;
  if (prepared === null) {
    const reason = setupError ?? t("messages:check.sceneNotLoaded");
    port.postMessage({ index, row: csvRow(name, null, reason), result: "error" });
    return;
  }
  try {
    const report = checkText(prepared, readOutputFile(file), name);
    port.postMessage({ index, row: csvRow(name, report), result: report.pass ? "pass" : "fail" });
  } catch (error) {
    port.postMessage({ index, row: csvRow(name, null, (error as Error).message), result: "error" });
  }
});
