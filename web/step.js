// web/step.js - the script of every step's page (web/step.html): starts the step's
// WebAssembly build on the canvas and wires up the timeline, the buttons and the file
// picker. The C++ side is common/window.cpp (the ase_* functions).
//
// URL parameters: size=WxH (the canvas, default 800x600), frame=N or time=SECONDS
// (the page opens paused at that moment, as the desktop's --frame / --time).
// For tests: window.aseReady turns true when the first frame is drawn;
// window.aseCapture() resolves with the next frame as a PNG data URL;
// window.aseLog holds what the program wrote to stdout and stderr.
"use strict";
(function () {
  const step = window.ASE_STEP;
  const $ = (id) => document.getElementById(id);
  const canvas = $("canvas"), status = $("status"), log = $("log");
  const params = new URLSearchParams(location.search);
  const args = [];
  const size = params.get("size") || "800x600";
  args.push("--size", size);
  if (params.has("frame")) args.push("--frame", params.get("frame"));
  if (params.has("time")) args.push("--time", params.get("time"));

  // embed=1: only the canvas and the timeline (a lesson page of the course site shows it).
  if (params.has("embed")) document.body.classList.add("embed");

  window.aseReady = false;
  window.aseFrames = 0;
  window.aseLog = { stdout: [], stderr: [] };
  const captures = [];
  window.aseCapture = () => new Promise((resolve, reject) => {
    captures.push(resolve);
    setTimeout(() => reject(new Error("no frame drawn within 20 s")), 20000);
  });

  function showLog(line) {
    log.hidden = false;
    log.textContent += line + "\n";
  }
  function setStatus(text, isError) {
    status.textContent = text;
    status.classList.toggle("error", !!isError);
  }

  const GLFW_KEY = { G: 71, F: 70, R: 82, P: 80, SPACE: 32 };
  let api = null;  // the exported functions, once the runtime is up
  let dragging = false;
  let uploads = 0;

  function updateTimeline() {
    const first = api.firstFrame(), last = api.lastFrame(), frame = api.frame();
    const slider = $("frame");
    const animated = last > first;
    slider.disabled = !animated;
    $("play").disabled = !animated;
    slider.min = first;
    slider.max = animated ? last : first + 1;
    if (!dragging) slider.value = frame;
    $("frame-label").textContent = animated ? "frame " + frame.toFixed(1) + " of " + last : "a still scene";
    $("play").textContent = api.playing() ? "Pause" : "Play";
    $("grid").setAttribute("aria-pressed", api.grid() ? "true" : "false");
    $("wire").setAttribute("aria-pressed", api.wireframe() ? "true" : "false");
  }

  window.Module = {
    canvas: canvas,
    arguments: args,
    print: (text) => { window.aseLog.stdout.push(text); console.log(text); },
    printErr: (text) => {
      // The program's own error lines (bad input in an opened file) are shown on the page.
      window.aseLog.stderr.push(text);
      showLog(text);
      console.warn(text);
    },
    setStatus: (text) => { if (text) setStatus(text); },
    onAbort: (what) => { setStatus("stopped: " + what, true); console.error("aborted: " + what); },
    onRuntimeInitialized: () => {
      const M = window.Module;
      api = {
        open: (file) => M.ccall("ase_open_model", "number", ["string"], [file]),
        setPlaying: M._ase_set_playing, playing: M._ase_playing,
        setFrame: M._ase_set_frame, frame: M._ase_frame,
        firstFrame: M._ase_first_frame, lastFrame: M._ase_last_frame,
        grid: M._ase_grid, wireframe: M._ase_wireframe, key: M._ase_key,
      };
      setStatus("running");
    },
    // Called by the C++ side after each frame is drawn, while its pixels are readable.
    aseFrameDrawn: () => {
      window.aseFrames++;
      if (!window.aseReady) {
        window.aseReady = true;
        setStatus(step.model + " - running");
      }
      while (captures.length) captures.shift()(canvas.toDataURL("image/png"));
      if (window.aseFrames % 4 === 1) updateTimeline();
    },
    // P, F12 or the button: the canvas as a PNG download.
    aseSaveScreenshot: (name) => {
      canvas.toBlob((blob) => {
        const a = document.createElement("a");
        a.href = URL.createObjectURL(blob);
        a.download = name;
        document.body.appendChild(a);
        a.click();
        a.remove();
        setTimeout(() => URL.revokeObjectURL(a.href), 1000);
      }, "image/png");
    },
  };

  // Buttons, slider.
  const press = (key) => () => { if (api) { api.key(key); updateTimeline(); canvas.focus(); } };
  $("play").addEventListener("click", press(GLFW_KEY.SPACE));
  $("grid").addEventListener("click", press(GLFW_KEY.G));
  $("wire").addEventListener("click", press(GLFW_KEY.F));
  $("reset").addEventListener("click", press(GLFW_KEY.R));
  $("shot").addEventListener("click", press(GLFW_KEY.P));
  const slider = $("frame");
  slider.addEventListener("pointerdown", () => { dragging = true; });
  slider.addEventListener("pointerup", () => { dragging = false; });
  slider.addEventListener("input", () => { if (api) { api.setFrame(Number(slider.value)); updateTimeline(); } });

  // The file picker: the chosen files are copied into the in-memory file system
  // (/upload), never sent anywhere; the step then loads the ASE file among them, and
  // finds its *BITMAP textures beside it, as on the desktop.
  $("file").addEventListener("change", async (event) => {
    const files = Array.from(event.target.files || []);
    const ase = files.find((f) => /\.ase$/i.test(f.name));
    if (!api) return;
    if (!ase) { setStatus("choose an .ASE file (and its textures)", true); return; }
    // A folder per choice: the model shown now stays readable until the new one has loaded.
    const FS = window.Module.FS;
    uploads++;
    const dir = "/upload/" + uploads;
    try { FS.mkdir("/upload"); } catch (e) { /* already there */ }
    FS.mkdir(dir);
    for (const f of files) FS.writeFile(dir + "/" + f.name, new Uint8Array(await f.arrayBuffer()));
    log.hidden = true;
    log.textContent = "";
    const result = api.open(dir + "/" + ase.name);
    if (result === 0) {
      $("model").textContent = ase.name;
      setStatus(ase.name + " - running");
    } else {
      setStatus(ase.name + " could not be read (see below); showing the previous model", true);
    }
    window.aseOpened = { name: ase.name, result: result };
    updateTimeline();
    canvas.focus();
  });

  window.addEventListener("error", (e) => setStatus("error: " + e.message, true));
  const script = document.createElement("script");
  script.src = step.name + ".js";
  script.onerror = () => { setStatus("cannot load " + script.src, true); console.error("cannot load " + script.src); };
  document.body.appendChild(script);
})();
