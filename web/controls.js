// The overlay: scene, variant and profile pickers, the scene's lights (a row each; the
// selected one is what the keys and a shift-drag move), the time of day where the scene's
// medium is an atmosphere (a slider that moves the sun), the graph's parameters (what the scene and
// the variant decide as read-only facts, then a group per stage with a control per parameter
// within its declared range: epigraph_frame::controls, as the window's overlay), and the
// per-pass GPU times. Every change goes through the viewer, which compiles the plan again; a
// change the graph rejects is shown and the last frame keeps running.

export class Controls {
  /** `viewer` is the WebViewer; `onError` shows a message that does not stop the frame. */
  constructor(viewer, onError) {
    this.viewer = viewer;
    this.onError = onError;
    this.status = document.getElementById("status");
    this.params = document.getElementById("params");
    this.lights = document.getElementById("lights");
    this.sky = document.getElementById("sky");
    this.hours = document.getElementById("time-of-day");
    this.hoursShown = document.getElementById("time-of-day-hours");
    // Only uniform blocks are written, nothing compiles: applied while it is dragged.
    this.hours.addEventListener("input", () => {
      try {
        viewer.set_time_of_day(Number(this.hours.value));
        document.getElementById("error").hidden = true;
      } catch (e) {
        this.onError(e instanceof Error ? e.message : String(e));
      }
      this.showSky();
    });
    this.timings = document.querySelector("#timings tbody");
    // Titles of the parameter groups the user closed.
    this.closed = new Set();
    this.picker("scene", (v) => viewer.set_scene(v));
    this.picker("variant", (v) => viewer.set_variant(v));
    this.picker("profile", (v) => viewer.set_profile(v));
  }

  /** Runs a change; refreshes the controls after, or shows why it was refused. */
  apply(change) {
    try {
      change();
      document.getElementById("error").hidden = true;
    } catch (e) {
      this.onError(e instanceof Error ? e.message : String(e));
    }
    this.refresh();
  }

  picker(id, set) {
    document.getElementById(id).addEventListener("change", (event) => {
      this.apply(() => set(event.target.value));
    });
  }

  /** Fills the pickers and parameters from the viewer's current state. */
  refresh() {
    const state = JSON.parse(this.viewer.controls());
    this.state = state;
    fill("scene", state.scenes, state.scene);
    fill("variant", state.variants, state.variant);
    fill("profile", ["", ...state.profiles], state.profile ?? "");
    this.showLights();
    this.showSky();
    this.params.replaceChildren(
      ...facts(state.facts),
      ...state.groups.map((g) => this.group(g)),
    );
    this.status.textContent =
      `${state.adapter} · ${state.screen[0]}x${state.screen[1]} · ` +
      (state.timestamps ? "GPU timestamps" : "no GPU timestamps");
    const m = state.memory;
    const mib = (bytes) => (bytes / (1024 * 1024)).toFixed(2);
    document.getElementById("memory").textContent =
      `${m.passes} passes · allocated ${mib(m.allocated)} MiB (requested ${mib(m.requested)}, ` +
      `peak live ${mib(m.peak_live)}, imported ${mib(m.imported)})`;
  }

  /** A row per light of the scene: swatch, index and kind, shadows, whether the frame renders
   * it; clicking a row selects its light (`button[data-light=K]`, `.selected` on the one). */
  showLights() {
    const list = JSON.parse(this.viewer.lights());
    // Rebuilt only when what a row shows changed, so that a click is not lost to a rebuild.
    const shown = JSON.stringify(list.map(({ at, ...row }) => row));
    if (shown === this.lightsShown) return;
    this.lightsShown = shown;
    const rows = list.map((l) => {
      const row = document.createElement("button");
      row.type = "button";
      row.className = l.selected ? "light selected" : "light";
      row.dataset.light = l.index;
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      const srgb = l.color.map((c) => Math.round(255 * Math.min(Math.max(c, 0), 1) ** (1 / 2.2)));
      swatch.style.background = `rgb(${srgb.join(", ")})`;
      const name = document.createElement("span");
      name.textContent = `${l.index} ${l.kind}`;
      const shadows = document.createElement("span");
      shadows.textContent = l.casts_shadows ? "shadows" : "no shadows";
      const rendered = document.createElement("span");
      rendered.textContent = l.rendered ? "rendered" : "not rendered";
      if (!l.rendered) rendered.className = "off";
      row.append(swatch, name, shadows, rendered);
      row.addEventListener("click", () => this.apply(() => this.viewer.select_light(l.index)));
      return row;
    });
    this.lights.replaceChildren(...rows);
  }

  /** The time-of-day slider (hours after midnight, 0 to 24 in tenths) where the scene's medium
   * is an atmosphere, hidden for any other scene (`time_of_day()` is then undefined). */
  showSky() {
    const hours = this.viewer.time_of_day();
    this.sky.hidden = hours === undefined;
    if (hours === undefined) return;
    if (document.activeElement !== this.hours) this.hours.value = hours;
    this.hoursShown.textContent = hours.toFixed(1);
  }

  /** A stage's controls under its title, open; a closed one stays closed across refreshes. */
  group(g) {
    const details = document.createElement("details");
    details.className = "group";
    details.dataset.group = g.title;
    details.open = !this.closed.has(g.title);
    details.addEventListener("toggle", () => {
      if (details.open) this.closed.delete(g.title);
      else this.closed.add(g.title);
    });
    const summary = document.createElement("summary");
    summary.textContent = g.title;
    details.append(summary, ...g.controls.map((p) => this.param(p)));
    return details;
  }

  /** A row: name, a slider where the range has both bounds, and a number box. */
  param(p) {
    const row = document.createElement("div");
    row.className = "param";
    const name = document.createElement("span");
    name.textContent = p.name;
    const number = document.createElement("input");
    number.type = "number";
    number.value = p.value;
    number.dataset.param = p.name;
    if (p.min !== null) number.min = p.min;
    if (p.max !== null) number.max = p.max;
    number.step = p.integer ? 1 : "any";
    const set = (value) => this.apply(() => this.viewer.set_param(p.name, Number(value)));
    number.addEventListener("change", () => set(number.value));
    row.append(name);
    if (p.min !== null && p.max !== null) {
      const slider = document.createElement("input");
      slider.type = "range";
      slider.min = p.min;
      slider.max = p.max;
      slider.step = p.integer ? 1 : (p.max - p.min) / 100;
      slider.value = p.value;
      // Applied on release, as the native overlay does: no recompile per step of a drag.
      slider.addEventListener("change", () => set(slider.value));
      slider.addEventListener("input", () => (number.value = slider.value));
      row.append(slider);
    } else {
      row.append(document.createElement("span"));
    }
    row.append(number);
    return row;
  }

  /** The medians of the last frames' per-pass times, and the frame rate. */
  showTimings(fps) {
    const t = JSON.parse(this.viewer.timings());
    const ms = (v) => (v === null ? "-" : v.toFixed(3));
    const rows = t.passes.map((p) => cells(p.name, ms(p.gpu_ms), p.cpu_record_us.toFixed(1)));
    rows.push(cells("frame", ms(t.frame_gpu_ms), t.cpu_record_us.toFixed(1)));
    this.timings.replaceChildren(...rows);
    const s = this.state;
    this.status.textContent =
      `${s.adapter} · ${s.screen[0]}x${s.screen[1]} · ${fps.toFixed(1)} fps · ` +
      `medians over ${t.frames} frames`;
  }
}

/** What the scene and the variant decide, a line each: "the scene decides: point light: yes · …". */
function facts(list) {
  const lines = [];
  for (const [by, title] of [["scene", "the scene decides"], ["variant", "the variant decides"]]) {
    const mine = list.filter((f) => f.by === by);
    if (mine.length === 0) continue;
    const line = document.createElement("p");
    line.className = "facts";
    line.dataset.by = by;
    const head = document.createElement("strong");
    head.textContent = `${title}: `;
    line.append(head);
    mine.forEach((f, i) => {
      const fact = document.createElement("span");
      fact.className = "fact";
      fact.dataset.param = f.name;
      fact.textContent = `${f.label}: ${f.text}`;
      line.append(...(i > 0 ? [" · ", fact] : [fact]));
    });
    lines.push(line);
  }
  return lines;
}

function fill(id, values, current) {
  const select = document.getElementById(id);
  select.replaceChildren(
    ...values.map((v) => {
      const option = document.createElement("option");
      option.value = v;
      option.textContent = v === "" ? "(none)" : v.replace(/^graphs\/scenes\//, "");
      option.selected = v === current;
      return option;
    }),
  );
}

function cells(...values) {
  const row = document.createElement("tr");
  for (const v of values) {
    const cell = document.createElement("td");
    cell.textContent = v;
    row.append(cell);
  }
  return row;
}
