import { type CourseTermKey, courseTerms } from "@animlab/core";

/** The course's terms in 简体中文, as the course guide writes them (the core glossary). */
export const terms = Object.fromEntries(Object.entries(courseTerms).map(([key, term]) => [key, term.zh])) as {
  readonly [K in CourseTermKey]: string;
};
