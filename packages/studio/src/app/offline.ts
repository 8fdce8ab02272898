/**
 * Registers the built studio's service worker (build/offlineServiceWorker.ts), so that once a
 * page has loaded, the studio opens and every lab works without a network. Production builds
 * only (the dev server has no sw.js); a browser without service workers, or a page served from
 * a file: URL, simply stays online-only.
 */
export function registerOfflineSupport(): void {
  if (!import.meta.env.PROD || !("serviceWorker" in navigator)) return;
  if (
    location.protocol !== "https:" &&
    location.hostname !== "localhost" &&
    location.hostname !== "127.0.0.1"
  )
    return;
  const register = () => {
    navigator.serviceWorker.register("./sw.js").catch(() => {
      // Refused (a private window, a policy): the studio works online as before.
    });
  };
  if (document.readyState === "complete") register();
  else window.addEventListener("load", register, { once: true });
}
