/**
 * A mesh file that cannot be used: the message is one line, `file: reason`. The studio shows it
 * as it is; the CLI turns it into a CliError (exit 2) with the file's full path as `file`.
 */
export class MeshFileError extends Error {
  constructor(
    readonly file: string,
    readonly reason: string,
  ) {
    super(`${file}: ${reason}`);
    this.name = "MeshFileError";
  }
}

/** Throws a MeshFileError naming `file`. */
export function failMeshFile(file: string, reason: string): never {
  throw new MeshFileError(file, reason);
}
