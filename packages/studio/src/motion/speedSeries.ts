/** Samples of each s(t), v(t), a(t) plot (core's speedSeries of the built motion). */
export const SERIES_SAMPLES = 241;
