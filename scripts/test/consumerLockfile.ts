import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";

/** One entry of a package-lock.json (lockfileVersion 3) `packages` map, as npm writes it. */
interface LockEntry {
  version?: string;
  resolved?: string;
  integrity?: string;
  link?: boolean;
  dependencies?: Record<string, string>;
  optionalDependencies?: Record<string, string>;
  peerDependencies?: Record<string, string>;
  peerDependenciesMeta?: Record<string, { optional?: boolean }>;
  devDependencies?: Record<string, string>;
  [field: string]: unknown;
}

/** A workspace package of the monorepo, given to the consumer as a packed tarball. */
export interface PackedWorkspace {
  /** The package name, e.g. "@animlab/core". */
  name: string;
  /** Its folder in the monorepo, e.g. "packages/core" (its key in the root lockfile). */
  folder: string;
  /** The tarball `npm pack` wrote. */
  tarball: string;
  /** How the consumer's package.json names the tarball, e.g. "file:../animlab-core-0.1.0.tgz". */
  spec: string;
}

/**
 * The package.json dependencies and the package-lock.json of a blank project that installs the
 * packed workspaces plus `extra` registry packages (name → exact version), built from the
 * monorepo's own lockfile: every third-party package the tarballs need is the very version and
 * integrity the monorepo installed, so `npm ci --offline` in that project takes them from npm's
 * cache (which the monorepo's own `npm ci` filled) and asks nothing of the registry — the
 * install a user without network makes from the tarballs alone.
 *
 * Each dependency is found as node finds it (the package's own node_modules, then its parents');
 * a workspace's nested dependency (packages/cli/node_modules/x) moves under the installed
 * package (node_modules/@animlab/cli/node_modules/x). Optional peers are left out; optional
 * dependencies are kept with their os/cpu fields, so npm skips the other platforms' builds.
 */
export function consumerLockfile(
  rootLockText: string,
  workspaces: readonly PackedWorkspace[],
  extra: Readonly<Record<string, string>>,
): { dependencies: Record<string, string>; lockfile: object } {
  const root = (JSON.parse(rootLockText) as { packages: Record<string, LockEntry> }).packages;
  const byName = new Map(workspaces.map((workspace) => [workspace.name, workspace]));
  const dependencies: Record<string, string> = {
    ...Object.fromEntries(workspaces.map((workspace) => [workspace.name, workspace.spec])),
    ...extra,
  };
  const packages: Record<string, LockEntry> = { "": { name: "consumer", dependencies } };

  /** The root-lockfile key node resolves `name` to from the package at key `from`. */
  const resolve = (from: string, name: string): string => {
    let at = from;
    for (;;) {
      const key = at === "" ? `node_modules/${name}` : `${at}/node_modules/${name}`;
      if (root[key]) return key;
      if (at === "")
        throw new Error(`the monorepo's lockfile has no ${name} (needed by ${from || "the consumer"})`);
      const cut = at.lastIndexOf("/node_modules/");
      at = cut < 0 ? "" : at.slice(0, cut);
    }
  };
  const consumerKey = (key: string): string => {
    for (const workspace of workspaces) {
      if (key === workspace.folder || key.startsWith(`${workspace.folder}/`))
        return `node_modules/${workspace.name}${key.slice(workspace.folder.length)}`;
    }
    return key;
  };

  const queue: [string, string][] = Object.keys(dependencies).map((name) => ["", name]);
  const done = new Set<string>();
  for (let next = queue.shift(); next; next = queue.shift()) {
    const [from, name] = next;
    const workspace = byName.get(name);
    const key = workspace ? workspace.folder : resolve(from, name);
    if (done.has(key)) continue;
    done.add(key);
    const entry = root[key];
    if (!entry) throw new Error(`the monorepo's lockfile has no entry ${key}`);
    if (workspace) {
      const { devDependencies: _dev, ...shipped } = entry;
      const digest = createHash("sha512").update(readFileSync(workspace.tarball)).digest("base64");
      packages[consumerKey(key)] = { ...shipped, resolved: workspace.spec, integrity: `sha512-${digest}` };
    } else {
      packages[consumerKey(key)] = entry;
    }
    const needed = [
      ...Object.keys(entry.dependencies ?? {}),
      ...Object.keys(entry.optionalDependencies ?? {}),
      ...Object.keys(entry.peerDependencies ?? {}).filter(
        (peer) => !entry.peerDependenciesMeta?.[peer]?.optional,
      ),
    ];
    for (const dependency of needed) queue.push([key, dependency]);
  }
  return { dependencies, lockfile: { name: "consumer", lockfileVersion: 3, requires: true, packages } };
}
