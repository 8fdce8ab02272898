/** A rectangle in view (pixel) coordinates: left, top, width, height. */
export interface LegendBox {
  x: number;
  y: number;
  width: number;
  height: number;
}

/**
 * Where a legend of `width` × `height` goes in a picture of `pictureWidth` × `pictureHeight`
 * so that it covers as little as possible of what is drawn (`points`: flat view coordinates of
 * the curves' vertices and the marks): the corner, `margin` from the edges, whose box holds the
 * fewest points within `clearance` of it (a stroke's half-width and a little air); the first of
 * top-left, top-right, bottom-left, bottom-right among equals. A legend placed where the fit
 * left empty room (a free band, an empty corner) covers nothing.
 */
export function legendPlacement(
  points: ArrayLike<number>,
  width: number,
  height: number,
  pictureWidth: number,
  pictureHeight: number,
  margin = 8,
  clearance = 4,
): LegendBox {
  const left = margin;
  const right = Math.max(margin, pictureWidth - margin - width);
  const top = margin;
  const bottom = Math.max(margin, pictureHeight - margin - height);
  const corners: LegendBox[] = [
    { x: left, y: top, width, height },
    { x: right, y: top, width, height },
    { x: left, y: bottom, width, height },
    { x: right, y: bottom, width, height },
  ];
  const counts = corners.map(() => 0);
  for (let i = 0; i + 1 < points.length; i += 2) {
    const x = points[i]!;
    const y = points[i + 1]!;
    corners.forEach((box, k) => {
      const inside =
        x >= box.x - clearance &&
        x <= box.x + box.width + clearance &&
        y >= box.y - clearance &&
        y <= box.y + box.height + clearance;
      if (inside) counts[k]! += 1;
    });
  }
  let best = 0;
  for (let k = 1; k < corners.length; k++) if (counts[k]! < counts[best]!) best = k;
  return corners[best]!;
}
