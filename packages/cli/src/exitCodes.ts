/**
 * Exit codes of the animlab command (documented in the README):
 *   0  success
 *   1  runtime failure (an output could not be written, a renderer failed)
 *   2  bad arguments or bad input (unknown option, unreadable or invalid scene file)
 */
export const EXIT_OK = 0;
export const EXIT_RUNTIME = 1;
export const EXIT_BAD_INPUT = 2;

/** An error that ends the command with a one-line reason and a chosen exit code. */
export class CliError extends Error {
  override readonly name = "CliError";
  readonly exitCode: number;
  constructor(message: string, exitCode: number) {
    super(message);
    this.exitCode = exitCode;
  }
}
