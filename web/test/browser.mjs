// web/test/browser.mjs - every viewer step's page in headless Chromium (software WebGL 2
// through SwiftShader), against the desktop goldens.
//
//   node web/test/browser.mjs WEB_DIR IMAGE_COMPARE GOLDEN_DIR OUT_DIR [STEP...]
//
// WEB_DIR is build-web/web (the pages), IMAGE_COMPARE the desktop build's
// image_compare, GOLDEN_DIR tests/golden. For each step the page is opened at 480x360
// and time 0, its first frame is read from the canvas (a PNG) and compared with
// GOLDEN_DIR/STEP/default.png under the browser rule (docs/web.md). A console error, an
// uncaught exception, a failed request or a line on the program's stderr fails the page.
// Then, on a few steps: G (grid off: pixels change, on again: the same picture), a drag
// (the camera moves), the timeline (frame 100 against its golden), the file picker (a
// model of our own loads, a broken one is refused and the previous model stays).
// Prints one line per check and the measured differences; exit 1 if any check fails.
import { chromium } from "playwright-core";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./serve.mjs";

const [webDir, imageCompare, goldenDir, outDir, ...only] = process.argv.slice(2);
if (!outDir) {
  console.error("usage: browser.mjs WEB_DIR IMAGE_COMPARE GOLDEN_DIR OUT_DIR [STEP...]");
  process.exit(2);
}
const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
// The browser rule (docs/web.md): the desktop's tolerance, 4/255 a channel, and at most
// 0.3 % of the pixels over it (the desktop allows 0.1 %). Measured: 0.058 % to 0.283 %
// (asa44_visibility), all on grid lines and edges that SwiftShader rasterises a pixel away from llvmpipe.
const MAX_FRACTION = process.env.ASE_WEB_MAX_FRACTION || "0.003";
// The warnings a step prints on its own lesson model, as on the desktop: asa42 reads no TCB keys
// yet, and its model's TCB box says so (asa43 plays it). Any other line on stderr fails the page.
const EXPECTED_STDERR = { asa42_keys: /: warning: \*CONTROL_(POS|ROT|SCALE)_TCB is not read / };
const chromiumPath = process.env.ASE_CHROMIUM || "/usr/bin/chromium";
fs.mkdirSync(outDir, { recursive: true });

let failures = 0;
const results = [];
function check(ok, what) {
  console.log(`${ok ? "PASS" : "FAIL"}: ${what}`);
  if (!ok) failures++;
  return ok;
}

function compare(actual, golden, diff, maxFraction = MAX_FRACTION) {
  const r = spawnSync(imageCompare, [actual, golden, "--diff", diff, "--max-fraction", String(maxFraction)],
    { encoding: "utf8" });
  const m = /pixels over \d+\/255: (\d+) of (\d+) \(([\d.]+) %.*largest channel difference (\d+)/.exec(r.stdout);
  return { pass: r.status === 0, text: r.stdout.trim() + r.stderr.trim(),
    differing: m ? Number(m[1]) : -1, percent: m ? Number(m[3]) : -1, maxDelta: m ? Number(m[4]) : -1 };
}

function savePng(dataUrl, file) {
  fs.writeFileSync(file, Buffer.from(dataUrl.replace(/^data:image\/png;base64,/, ""), "base64"));
}

// Opens a page and watches it: console errors, page errors, failed requests.
async function openPage(browser, url, problems) {
  const page = await browser.newPage({ viewport: { width: 1000, height: 800 }, acceptDownloads: true });
  page.on("console", (m) => { if (m.type() === "error") problems.push("console error: " + m.text()); });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("requestfailed", (r) => problems.push("request failed: " + r.url() + " " + (r.failure() || {}).errorText));
  page.on("response", (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(url);
  await page.waitForFunction(() => window.aseReady === true, null, { timeout: 90000 });
  return page;
}

async function capture(page, file) {
  const url = await page.evaluate(() => window.aseCapture());
  savePng(url, file);
  return url;
}

const server = await serve(webDir);
const base = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ["--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
    "--no-sandbox", "--disable-dev-shm-usage"],
});
const steps = only.length ? only
  : fs.readFileSync(path.join(webDir, "steps.txt"), "utf8").split("\n").filter(Boolean);

try {
  for (const step of steps) {
    const problems = [];
    const t0 = Date.now();
    let page;
    try {
      page = await openPage(browser, `${base}/${step}/?size=480x360&time=0`, problems);
    } catch (e) {
      check(false, `${step}: the page draws no frame (${e.message.split("\n")[0]}) ${problems.join("; ")}`);
      continue;
    }
    const actual = path.join(outDir, `${step}-browser.png`);
    await capture(page, actual);
    const stderr = await page.evaluate(() => window.aseLog.stderr);
    for (const line of stderr) if (!(EXPECTED_STDERR[step] && EXPECTED_STDERR[step].test(line))) problems.push("stderr: " + line);
    const r = compare(actual, path.join(goldenDir, step, "default.png"), path.join(outDir, `${step}-diff.png`));
    results.push({ step, ...r, seconds: (Date.now() - t0) / 1000 });
    check(problems.length === 0, `${step}: loads with no error${problems.length ? ": " + problems.join("; ") : ""}`);
    check(r.pass, `${step}: canvas against tests/golden/${step}/default.png: ${r.text}`);
    await page.close();
  }

  // Interaction, on the textured step (or the first one asked for).
  const interactive = steps.includes("asa13_texture") ? "asa13_texture" : steps[0];
  {
    const problems = [];
    const page = await openPage(browser, `${base}/${interactive}/?size=480x360&time=0`, problems);
    const before = await capture(page, path.join(outDir, "interact-0-start.png"));
    await page.keyboard.press("g");
    const noGrid = await capture(page, path.join(outDir, "interact-1-no-grid.png"));
    check(noGrid !== before && (await page.evaluate(() => Module._ase_grid())) === 0, `${interactive}: G hides the grid (pixels change)`);
    await page.keyboard.press("g");
    const gridAgain = await capture(page, path.join(outDir, "interact-2-grid-again.png"));
    check(gridAgain === before, `${interactive}: G again shows the same picture as before`);
    await page.keyboard.press("f");
    const wire = await capture(page, path.join(outDir, "interact-2b-wireframe.png"));
    check(wire !== before && (await page.evaluate(() => Module._ase_wireframe())) === 1,
      `${interactive}: F draws the wireframe (the edges as lines; pixels change)`);
    await page.keyboard.press("f");
    check((await capture(page, path.join(outDir, "interact-2c-filled.png"))) === before, `${interactive}: F again fills the faces`);
    const box = await page.locator("#canvas").boundingBox();
    await page.mouse.move(box.x + 240, box.y + 180);
    await page.mouse.down();
    await page.mouse.move(box.x + 320, box.y + 150, { steps: 8 });
    await page.mouse.up();
    const dragged = await capture(page, path.join(outDir, "interact-3-dragged.png"));
    check(dragged !== before, `${interactive}: a left drag orbits the camera (pixels change)`);
    await page.keyboard.press("r");
    const reset = await capture(page, path.join(outDir, "interact-4-reset.png"));
    check(reset === before, `${interactive}: R resets the camera (the first picture again)`);

    // The screenshot button: a PNG download of the canvas, named as the desktop names it.
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#shot")]);
    const shotFile = path.join(outDir, "interact-4b-" + download.suggestedFilename());
    await download.saveAs(shotFile);
    const shot = compare(shotFile, path.join(outDir, "interact-4-reset.png"), path.join(outDir, "interact-4b-diff.png"), 0);
    check(download.suggestedFilename() === `${interactive}-1.png` && shot.pass,
      `${interactive}: the Screenshot button downloads ${download.suggestedFilename()}, the picture on the canvas (${shot.text})`);

    // The file picker: a model of the repository that is not this step's, then a broken file.
    await page.setInputFiles("#file", path.join(repo, "models/asa00_torus.ASE"));
    await page.waitForFunction(() => window.aseOpened && window.aseOpened.name === "asa00_torus.ASE");
    const opened = await page.evaluate(() => window.aseOpened.result);
    const torus = await capture(page, path.join(outDir, "interact-5-torus.png"));
    check(opened === 0 && torus !== before, `${interactive}: the file picker opens asa00_torus.ASE (result ${opened})`);
    // A textured export of the corpus with its two bitmaps, against the desktop's golden.
    const corpus = process.env.ASE_CORPUS_DIR || path.join(repo, "../shared/corpus");
    const palm = path.join(corpus, "WGA2OutdoorsEditor/Data/Source/Terrain/Objects");
    let last = torus;
    if (interactive === "asa13_texture" && fs.existsSync(palm)) {
      await page.setInputFiles("#file", ["palmtree.ASE", "TREETRNK.jpg", "palmfrnd.jpg"].map((f) => path.join(palm, f)));
      await page.waitForFunction(() => window.aseOpened.name === "palmtree.ASE");
      const file = path.join(outDir, "interact-5b-palmtree.png");
      last = await capture(page, file);
      const t = compare(file, path.join(goldenDir, interactive, "palmtree.png"), path.join(outDir, "interact-5b-diff.png"));
      check(t.pass, `${interactive}: palmtree.ASE with its textures through the file picker, against palmtree.png: ${t.text}`);
    } else {
      console.log(`SKIP: the textured file through the picker (no corpus at ${corpus})`);
    }
    const broken = path.join(repo, "tests/malformed/face_index_out_of_range.ASE");
    await page.setInputFiles("#file", broken);
    await page.waitForFunction(() => window.aseOpened.name === "face_index_out_of_range.ASE");
    const refused = await page.evaluate(() => ({ result: window.aseOpened.result, log: document.getElementById("log").textContent }));
    const after = await capture(page, path.join(outDir, "interact-6-after-broken.png"));
    check(refused.result === 1 && /error: \*MESH_FACE/.test(refused.log) && after === last,
      `${interactive}: a broken file is refused with its error line (${refused.log.trim()}) and the previous model stays`);
    const real = problems.filter((p) => !/face_index_out_of_range/.test(p));
    const stderr = (await page.evaluate(() => window.aseLog.stderr)).filter((l) => !/face_index_out_of_range|warning:/.test(l));
    for (const line of stderr) real.push("stderr: " + line);
    check(real.length === 0, `${interactive}: interaction with no console error${real.length ? ": " + real.join("; ") : ""}`);
    await page.close();
  }

  // The timeline, on the newest animated step: the slider's frame against its golden.
  const animated = ["asa26_interpolation", "asa25_hierarchic"].find((s) => steps.includes(s));
  if (animated) {
    const problems = [];
    const page = await openPage(browser, `${base}/${animated}/?size=480x360&time=0`, problems);
    await page.locator("#frame").fill("100");
    await page.waitForFunction(() => Math.abs(Module._ase_frame() - 100) < 1e-6 && !Module._ase_playing());
    const file = path.join(outDir, "timeline-frame100.png");
    await capture(page, file);
    const r = compare(file, path.join(goldenDir, animated, "arm_frame100.png"), path.join(outDir, "timeline-diff.png"));
    check(r.pass, `${animated}: the frame slider at 100 against arm_frame100.png: ${r.text}`);
    await page.click("#play");
    await page.waitForFunction(() => Module._ase_playing() === 1 && Math.abs(Module._ase_frame() - 100) > 1);
    check(true, `${animated}: Play runs the clock from the slider's frame`);
    check(problems.length === 0, `${animated}: the timeline with no console error${problems.length ? ": " + problems.join("; ") : ""}`);
    await page.close();
  }
} finally {
  await browser.close();
  server.close();
}

console.log("\nstep                    pixels over 4/255    largest   load+draw");
for (const r of results)
  console.log(`${r.step.padEnd(24)}${String(r.differing).padStart(6)} (${r.percent.toFixed(4)} %)   ${String(r.maxDelta).padStart(4)}/255   ${r.seconds.toFixed(1)} s`);
fs.writeFileSync(path.join(outDir, "differences.json"), JSON.stringify(results, null, 1));
console.log(failures ? `\n${failures} check(s) failed` : "\nall browser checks passed");
process.exit(failures ? 1 : 0);
