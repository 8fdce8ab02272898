/** The Stanford bunny (npm `bunny`): vertex positions and triangle cells. */
declare module "bunny" {
  export const positions: number[][];
  export const cells: number[][];
}
