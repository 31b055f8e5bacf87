// The page: starts the viewer on the canvas with the query's options, runs one frame per
// animation frame, and exposes `window.epigraph` for tests (frame count, readback, errors,
// the selected light and the light list).
import init, { WebViewer } from "./epigraph_web.js";
import { Controls } from "./controls.js";
import { FlyInput } from "./input.js";

const canvas = document.getElementById("frame");
const errorBox = document.getElementById("error");
const status = document.getElementById("status");

// What tests read: `state` is starting, running or failed; `error` the message shown.
const hooks = { state: "starting", error: null, fps: 0, frames: () => 0 };
window.epigraph = hooks;

/** Shows `message` on the page and in the console; `fatal` stops the frame loop. */
function report(message, fatal) {
  errorBox.textContent = message;
  errorBox.hidden = false;
  console.error(message);
  if (fatal) {
    hooks.state = "failed";
    hooks.error = message;
    status.textContent = "stopped: see the error";
  }
}

/** The text of what wasm threw or rejected with. */
function text(e) {
  return e instanceof Error ? e.message : String(e);
}

/** Base64 of bytes, for tests that take the frame out of the page. */
function base64(bytes) {
  let binary = "";
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return btoa(binary);
}

/** Vendor and architecture of the browser's adapter: what WebGPU tells of it, for the status. */
async function adapterLabel() {
  const adapter = navigator.gpu ? await navigator.gpu.requestAdapter() : null;
  const info = adapter?.info;
  return info ? [info.vendor, info.architecture, info.description].filter(Boolean).join(" ") : "";
}

async function main() {
  await init();
  const query = JSON.stringify([...new URLSearchParams(location.search)]);
  let viewer;
  try {
    viewer = await WebViewer.start(canvas, query, await adapterLabel());
  } catch (e) {
    report(text(e), true);
    return;
  }
  const controls = new Controls(viewer, (message) => report(message, false));
  controls.refresh();
  const fly = new FlyInput(viewer, canvas, (message) => report(message, false));
  hooks.frames = () => viewer.presented();
  hooks.readFrame = async () => {
    const [width, height] = viewer.screen();
    const pixels = await viewer.read_frame();
    return { width, height, rgba: base64(pixels) };
  };
  hooks.timings = () => JSON.parse(viewer.timings());
  hooks.controls = () => JSON.parse(viewer.controls());
  hooks.light = () => Array.from(viewer.light());
  hooks.lights = () => JSON.parse(viewer.lights());
  hooks.timeOfDay = () => viewer.time_of_day() ?? null;
  hooks.state = "running";

  // Frame rate over the last second of animation frames.
  let windowStart = performance.now();
  let windowFrames = 0;
  let last = windowStart;
  const loop = (now) => {
    fly.step(Math.min((now - last) / 1000, 0.25));
    last = now;
    try {
      viewer.frame();
    } catch (e) {
      report(text(e), true);
      return;
    }
    windowFrames += 1;
    if (now - windowStart >= 1000) {
      hooks.fps = (windowFrames * 1000) / (now - windowStart);
      windowStart = now;
      windowFrames = 0;
      controls.showTimings(hooks.fps);
      // A move can take a spot out of the view or into it.
      controls.showLights();
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
}

main().catch((e) => report(text(e), true));
