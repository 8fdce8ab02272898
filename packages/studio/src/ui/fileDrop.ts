import type { StudioCommands } from "../app/studioCommands.js";

/** Dropping a .json file anywhere on the page opens it (validated by core, like Open…). */
export function installFileDrop(target: HTMLElement, actions: StudioCommands): void {
  const hasFiles = (event: DragEvent) => event.dataTransfer?.types.includes("Files") ?? false;
  target.addEventListener("dragover", (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
    target.classList.add("drop-target");
  });
  target.addEventListener("dragleave", (event) => {
    if (event.relatedTarget === null) target.classList.remove("drop-target");
  });
  target.addEventListener("drop", (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    target.classList.remove("drop-target");
    const file = event.dataTransfer?.files[0];
    if (file) void actions.openFile(file);
  });
}

/**
 * A lab's own drop target inside the page: a file `accepts` takes (an SVG shape, a mesh) dropped
 * on `target` goes to `onFile` and not on to the page's drop (installFileDrop), whose drop
 * highlight is cleared; other files go on to the page.
 */
export function installLabFileDrop(
  target: HTMLElement,
  accepts: (file: File) => boolean,
  onFile: (file: File) => void,
): void {
  target.addEventListener("drop", (event) => {
    const file = event.dataTransfer?.files[0];
    if (!file || !accepts(file)) return;
    event.preventDefault();
    event.stopPropagation();
    document.body.classList.remove("drop-target");
    onFile(file);
  });
}
