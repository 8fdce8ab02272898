/** The part of flubber 0.4.2 (devDependency, no types of its own) the comparison tests call. */
declare module "flubber" {
  interface FlubberOptions {
    maxSegmentLength?: number | false;
    string?: boolean;
  }
  type Shape = string | number[][];
  const flubber: {
    interpolate(from: Shape, to: Shape, options?: FlubberOptions): (t: number) => string;
  };
  export default flubber;
}
