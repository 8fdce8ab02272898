import { type CourseTermKey, courseTerms } from "@animlab/core";

/**
 * The course's terms in English, from the core glossary (`courseTerms`, shared with the studio):
 * the other namespaces nest them (`$t(terms:tension)`), so a term is written once.
 */
export const terms = Object.fromEntries(Object.entries(courseTerms).map(([key, term]) => [key, term.en])) as {
  readonly [K in CourseTermKey]: string;
};
