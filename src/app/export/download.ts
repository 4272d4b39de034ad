/** Saving what the app made: a canvas as PNG, or any Blob, as a download. */
export function downloadBlob(blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  a.style.display = 'none';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export function canvasToPng(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) => {
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the canvas could not be encoded as PNG'))), 'image/png');
  });
}

/** Several canvases side by side on a white background, with a caption (the plots as one picture). */
export function composeSideBySide(canvases: readonly HTMLCanvasElement[], caption: string): HTMLCanvasElement {
  const pad = 8;
  const captionH = 22;
  const out = document.createElement('canvas');
  out.width = canvases.reduce((w, c) => w + c.width + pad, pad);
  out.height = Math.max(1, ...canvases.map((c) => c.height)) + 2 * pad + captionH;
  const g = out.getContext('2d');
  if (!g) throw new Error('no 2D canvas context');
  g.fillStyle = '#fff';
  g.fillRect(0, 0, out.width, out.height);
  g.fillStyle = '#222';
  g.font = '14px system-ui, sans-serif';
  g.fillText(caption, pad, pad + 14);
  let x = pad;
  for (const c of canvases) {
    g.drawImage(c, x, pad + captionH);
    x += c.width + pad;
  }
  return out;
}
