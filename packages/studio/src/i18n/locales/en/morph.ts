export const morph = {} as const;
