/** The part of gltf-validator 2.0.0-dev.3.10 (devDependency, no types of its own) the tests call. */
declare module "gltf-validator" {
  interface ValidationMessage {
    code: string;
    message: string;
    pointer?: string;
    severity: number;
  }
  interface ValidationReport {
    issues: { numErrors: number; numWarnings: number; numInfos: number; messages: ValidationMessage[] };
  }
  export function validateBytes(
    data: Uint8Array,
    options?: Record<string, unknown>,
  ): Promise<ValidationReport>;
}
