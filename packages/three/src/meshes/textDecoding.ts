/**
 * TextDecoder is a global of every JavaScript host animlab runs in (browsers, Node >= 11, Web
 * Workers); this package compiles against lib ES2022 only (no DOM, no Node types), so its shape
 * is declared here.
 */
declare const TextDecoder: new (label?: string) => { decode(input?: Uint8Array): string };

/** The bytes as UTF-8 text (invalid sequences become U+FFFD). */
export const utf8Text = (bytes: Uint8Array): string => new TextDecoder().decode(bytes);

/** The bytes as Latin-1 text: one character per byte (for headers of binary formats). */
export const latin1Text = (bytes: Uint8Array): string => new TextDecoder("latin1").decode(bytes);
