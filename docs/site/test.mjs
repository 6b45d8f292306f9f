// docs/site/test.mjs - every page of the built site in headless Chromium.
//
//   node docs/site/test.mjs SITE_DIR
//
// Each page of SITE_DIR/pages.txt is served on 127.0.0.1 and opened: it fails on a
// console error (in the page or its live canvas), an uncaught exception, a failed
// request, an image that does not load, or a link to a file of the site that is not
// there. A lesson page's live canvas must draw its first frame. A page under ko/ or
// of a Korean README (….ko.md.html) is lang="ko", every other lang="en"; a page and
// its page in the other language (NAME.html and ko/NAME.html, README.md.html and
// README.ko.md.html) link to each other in the header (a.lang, the language switch;
// the glossary, Korean only, has none). A screenshot of each
// page (the first 2400 pixels; one screen of a repository file's page) goes to
// SITE_DIR/screenshots/.
import { createRequire } from "node:module";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const require = createRequire(path.join(repo, "web/package.json"));
const { chromium } = require("playwright-core");
const { serve } = await import(path.join(repo, "web/test/serve.mjs"));

const site = path.resolve(process.argv[2] || "build-site");
const shots = path.join(site, "screenshots");
fs.rmSync(shots, { recursive: true, force: true });
fs.mkdirSync(shots, { recursive: true });
const pages = fs.readFileSync(path.join(site, "pages.txt"), "utf8").split("\n").filter(Boolean);
const server = await serve(site);
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({
  executablePath: process.env.ASE_CHROMIUM || "/usr/bin/chromium",
  args: ["--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
    "--no-sandbox", "--disable-dev-shm-usage"],
});
let failures = 0;
const links = new Map();  // URL -> a page that links to it
const anchors = [];  // [URL, anchor, the page that links to it]
const idsOf = new Map();  // URL of a page -> the ids of its elements
try {
  // One tab for every page (a new tab each time costs more than the page itself).
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  let problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push("console error: " + m.text()); });
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  page.on("requestfailed", (r) => problems.push("request failed: " + r.url()));
  page.on("response", (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  for (const name of pages) {
    problems = [];
    await page.goto(base + name, { waitUntil: "load" });
    // A live canvas: wait for its first frame.
    for (const frame of page.frames()) {
      if (frame === page.mainFrame()) continue;
      try {
        await frame.waitForFunction(() => window.aseReady === true, null, { timeout: 90000 });
      } catch (e) {
        problems.push("the live canvas draws no frame: " + frame.url());
      }
    }
    const found = await page.evaluate(() => ({
      images: [...document.images].map((i) => ({ src: i.currentSrc || i.src, ok: i.complete && i.naturalWidth > 0 })),
      links: [...document.querySelectorAll("a[href]")].map((a) => a.href),
      diff: document.getElementById("diff-data") ? document.querySelectorAll(".d2h-file-wrapper").length : -1,
      highlighted: document.querySelectorAll(".d2h-code-line-ctn .hljs-keyword, .d2h-code-line-ctn .hljs-comment").length,
      lang: document.documentElement.lang,
      ids: [...document.querySelectorAll("[id]")].map((e) => e.id),
      switchTo: [...document.querySelectorAll("header.site a.lang")].map((a) => a.href),
    }));
    // Korean: the pages under ko/ and the Korean READMEs (repo/.../README.ko.md.html).
    const korean = name.startsWith("ko/") || name.endsWith(".ko.md.html");
    if (found.lang !== (korean ? "ko" : "en")) problems.push(`the page is lang="${found.lang}", not "${korean ? "ko" : "en"}"`);
    const other = name.startsWith("ko/") ? name.slice(3) : name.endsWith(".ko.md.html") ? name.replace(/\.ko\.md\.html$/, ".md.html")
      : name.endsWith("README.md.html") ? name.replace(/\.md\.html$/, ".ko.md.html") : "ko/" + name;
    if (pages.includes(other) && !found.switchTo.includes(base + other)) problems.push("no language switch to " + other);
    if (found.switchTo.length > 1) problems.push("more than one language switch");
    for (const img of found.images) if (!img.ok) problems.push("image does not load: " + img.src);
    if (found.diff === 0) problems.push("the code diff shows no file");
    if (found.diff > 0 && found.highlighted === 0) problems.push("the code diff has no syntax colour");
    idsOf.set(base + name, new Set(found.ids));
    for (const l of found.links) {
      if (!l.startsWith(base)) continue;
      const [u, anchor] = l.split("#");
      if (!links.has(u)) links.set(u, name);
      if (anchor) anchors.push([u, decodeURIComponent(anchor), name]);
    }
    // The site's own pages down to 2400 pixels; the repository's files (code listings) one screen.
    const height = name.startsWith("repo/") ? 900 : Math.min(2400, await page.evaluate(() => document.body.scrollHeight));
    await page.screenshot({ path: path.join(shots, name.replace(/\//g, "__").replace(/\.html$/, ".png")),
      fullPage: true, clip: { x: 0, y: 0, width: 1200, height } });
    if (problems.length) failures++;
    console.log(`${problems.length ? "FAIL" : "PASS"}: ${name}${found.diff > 0 ? ` (diff of ${found.diff} files)` : ""}${problems.length ? "\n  " + problems.join("\n  ") : ""}`);
  }
  for (const [url, from] of links) {
    const r = await fetch(url);
    if (r.status !== 200) { failures++; console.log(`FAIL: ${from} links to ${url}: HTTP ${r.status}`); }
  }
  // A link to a heading lands on one (the pages' ids are the headings GitHub would make).
  for (const [url, anchor, from] of anchors) {
    const ids = idsOf.get(url);
    if (ids && !ids.has(anchor)) { failures++; console.log(`FAIL: ${from} links to ${url}#${anchor}: no such heading`); }
  }
  console.log(`${links.size} links checked, ${anchors.length} of them to a heading`);
} finally {
  await browser.close();
  server.close();
}
console.log(failures ? `${failures} page(s) or link(s) failed` : `all ${pages.length} pages passed; screenshots in ${shots}`);
process.exit(failures ? 1 : 0);
