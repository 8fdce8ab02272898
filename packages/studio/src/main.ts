import "./styles.css";
import { registerOfflineSupport } from "./app/offline.js";
import { startStudio } from "./app/studio.js";

const root = document.getElementById("app");
if (!root) throw new Error("animlab studio: #app element missing from index.html");
startStudio(root);
registerOfflineSupport();
