import "./styles.css";
import { registerOfflineSupport } from "./app/offline.js";
import { startStudio } from "./app/studio.js";
// First: i18next is initialized when this module is evaluated, before any catalog lookup.
import { applyDocumentLanguage } from "./i18n/index.js";

applyDocumentLanguage();
const root = document.getElementById("app");
if (!root) throw new Error("animlab studio: #app element missing from index.html");
startStudio(root);
registerOfflineSupport();
