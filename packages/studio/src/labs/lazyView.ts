/**
 * A view whose code is loaded on first use (the three.js views: a 2D session never downloads
 * three.js or creates a WebGL context).
 */
export class LazyView<T> {
  private view: T | null = null;
  private loading = false;

  constructor(
    private readonly load: () => Promise<T>,
    private readonly onReady: (view: T) => void,
    private readonly onError: (error: unknown) => void,
  ) {}

  /** The view, or null while it loads; the first call starts loading. */
  get(): T | null {
    if (this.view || this.loading) return this.view;
    this.loading = true;
    this.load()
      .then((view) => {
        this.view = view;
        this.onReady(view);
      })
      .catch((error: unknown) => this.onError(error));
    return null;
  }

  /** The view if it has been loaded, without starting a load. */
  get loaded(): T | null {
    return this.view;
  }
}
