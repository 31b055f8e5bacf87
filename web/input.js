// The fly camera's and the light's input, as the window viewer takes them: drag on the canvas
// to look, W A S D to fly, Q E down and up; arrow keys and PgUp PgDn (or a shift-drag) move the
// light. Keys typed into the overlay's boxes move nothing.

const AXES = { KeyW: [0, 1], KeyS: [0, -1], KeyD: [1, 1], KeyA: [1, -1], KeyE: [2, 1], KeyQ: [2, -1] };
const LIGHT_AXES = {
  ArrowRight: [0, 1], ArrowLeft: [0, -1], PageUp: [1, 1], PageDown: [1, -1],
  ArrowDown: [2, 1], ArrowUp: [2, -1],
};

export class FlyInput {
  /** Listens on `canvas` (drags) and the window (keys); `onError` shows a refused move. */
  constructor(viewer, canvas, onError) {
    this.viewer = viewer;
    this.onError = onError;
    this.held = new Set();
    canvas.addEventListener("pointerdown", (e) => canvas.setPointerCapture(e.pointerId));
    canvas.addEventListener("pointermove", (e) => {
      if (!(e.buttons & 1)) return;
      if (e.shiftKey) this.run(() => viewer.drag_light(e.movementX, e.movementY));
      else this.run(() => viewer.look(e.movementX, e.movementY));
    });
    const typing = (e) => e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement;
    window.addEventListener("keydown", (e) => {
      if (typing(e) || !(AXES[e.code] || LIGHT_AXES[e.code])) return;
      // Arrows and page keys would scroll the page.
      e.preventDefault();
      this.held.add(e.code);
    });
    window.addEventListener("keyup", (e) => this.held.delete(e.code));
    window.addEventListener("blur", () => this.held.clear());
  }

  /** Flies the camera and moves the light for `seconds` along the held keys. */
  step(seconds) {
    if (this.held.size === 0) return;
    const fly = [0, 0, 0];
    const light = [0, 0, 0];
    for (const code of this.held) {
      if (AXES[code]) fly[AXES[code][0]] += AXES[code][1];
      else light[LIGHT_AXES[code][0]] += LIGHT_AXES[code][1];
    }
    if (fly.some((v) => v !== 0)) this.run(() => this.viewer.fly(fly[0], fly[1], fly[2], seconds));
    if (light.some((v) => v !== 0)) {
      this.run(() => this.viewer.step_light(light[0], light[1], light[2], seconds));
    }
  }

  run(move) {
    try {
      move();
    } catch (e) {
      this.onError(e instanceof Error ? e.message : String(e));
    }
  }
}
