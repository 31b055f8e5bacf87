// The fly camera's input, as the window viewer takes it: drag on the canvas to look, W A S D
// to fly, Q E down and up. Keys typed into the overlay's boxes are not flying.

const AXES = { KeyW: [0, 1], KeyS: [0, -1], KeyD: [1, 1], KeyA: [1, -1], KeyE: [2, 1], KeyQ: [2, -1] };

export class FlyInput {
  /** Listens on `canvas` (drags) and the window (keys); `onError` shows a refused move. */
  constructor(viewer, canvas, onError) {
    this.viewer = viewer;
    this.onError = onError;
    this.held = new Set();
    canvas.addEventListener("pointerdown", (e) => canvas.setPointerCapture(e.pointerId));
    canvas.addEventListener("pointermove", (e) => {
      if (e.buttons & 1) this.run(() => viewer.look(e.movementX, e.movementY));
    });
    const typing = (e) => e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
    window.addEventListener("keydown", (e) => !typing(e) && AXES[e.code] && this.held.add(e.code));
    window.addEventListener("keyup", (e) => this.held.delete(e.code));
    window.addEventListener("blur", () => this.held.clear());
  }

  /** Flies for `seconds` along the held keys. */
  step(seconds) {
    if (this.held.size === 0) return;
    const axis = [0, 0, 0];
    for (const code of this.held) axis[AXES[code][0]] += AXES[code][1];
    this.run(() => this.viewer.fly(axis[0], axis[1], axis[2], seconds));
  }

  run(move) {
    try {
      move();
    } catch (e) {
      this.onError(e instanceof Error ? e.message : String(e));
    }
  }
}
