/**
 * Core's errors in the CLI's language. Core builds English sentences (AnimlabInputError,
 * SceneValidationError from zod's issues) and keeps the structured data beside them; the CLI
 * never parses core's English. The choice, per error:
 *
 * - AnimlabInputError carries `field`, `value` and `allowed`: the sentence is rebuilt from them
 *   in the catalog ("{{field}} must be {{allowed}}; got {{value}}", which is core's English
 *   word for word; "{{field}} 必须是 {{allowed}}；实际为 {{value}}" in zh-CN). `allowed` is core's
 *   English phrase ("an integer in [0, 24]"): it stays English in zh-CN, inside the Chinese frame.
 * - A scene validation issue carries its JSON path and core's (zod's) English message, which
 *   already names the value ("(got 1.5)", "(missing)"); zod's issue codes are not kept in
 *   SceneIssue, so there is no code to translate by: the Chinese frame names the file and the
 *   field path and keeps core's English detail after them.
 */
import type { AnimlabInputError, SceneIssue, SceneValidationError } from "@animlab/core";
import { describeValue } from "@animlab/core";
import { t } from "./index.js";

/** An AnimlabInputError's sentence in the CLI's language. */
export function inputErrorText(error: AnimlabInputError): string {
  return t("messages:core.input", {
    field: error.field,
    allowed: error.allowed,
    value: describeValue(error.value),
  });
}

/** One scene issue as a line: `path.points[3][1]: …` (the message alone for the whole document). */
export function issueText(issue: SceneIssue): string {
  return issue.path
    ? t("messages:core.issue", { path: issue.path, detail: issue.message })
    : t("messages:core.issueDocument", { detail: issue.message });
}

/** The one-line summary of an invalid scene file: its first issue and how many more. */
export function invalidSceneText(error: SceneValidationError, file: string): string {
  const [first] = error.issues;
  if (!first) return error.message;
  const more = error.issues.length - 1;
  return t("messages:core.invalidScene", {
    file,
    issue: issueText(first),
    more: more > 0 ? t("messages:core.invalidSceneMore", { count: more }) : "",
  });
}

/** `{{option}}: {{detail}}` for an AnimlabInputError caused by a command-line option. */
export function optionErrorText(option: string, error: AnimlabInputError): string {
  return t("messages:core.option", { option, detail: inputErrorText(error) });
}
