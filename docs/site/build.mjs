// docs/site/build.mjs - the course as a static website (docs/site/build.sh runs it).
//
//   node docs/site/build.mjs OUT_DIR WEB_DIR
//
// OUT_DIR/index.html   the series: a card per step, then docs/index.md
// OUT_DIR/STEP.html    a page per lesson: its screenshot (the golden), its live canvas
//                      (the web build, WEB_DIR, copied to OUT_DIR/live/), the teacher's
//                      notes (docs/STEP.md), the code diff against the step before
//                      (docs/step-diff.sh) with syntax colour and line numbers
// OUT_DIR/NAME.html    the other docs pages (conventions.md, ...)
// OUT_DIR/ko/...       the same in Korean, from docs/ko/ (lang="ko"): the series
//                      (docs/ko/index.md), a page per lesson translated, the glossary;
//                      every page whose source has a page in the other language
//                      (docs/X.md and docs/ko/X.md, README.md and README.ko.md) links
//                      to it in its header (the language switch)
// OUT_DIR/repo/...     every other repository file a page links to: Markdown rendered,
//                      code highlighted with line numbers, folders listed, images copied
// Libraries (npm, web/package-lock.json): marked (Markdown), highlight.js (code),
// diff2html (diffs); their browser files are copied into OUT_DIR/vendor/.
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const require = createRequire(path.join(repo, "web/package.json"));
const { Marked } = require("marked");
const hljs = require("highlight.js");

const [outArg, webArg] = process.argv.slice(2);
if (!outArg) { console.error("usage: build.mjs OUT_DIR [WEB_DIR]"); process.exit(2); }
const out = path.resolve(outArg);
const webDir = webArg ? path.resolve(webArg) : null;
fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });

const escapeHtml = (s) => s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
const exists = (p) => fs.existsSync(p);
const rel = (fromPage, toFile) => {
  const r = path.relative(path.dirname(fromPage), toFile).split(path.sep).join("/");
  return r === "" ? path.basename(toFile) : r;
};

// --- The steps -------------------------------------------------------------------
const steps = fs.readdirSync(path.join(repo, "steps")).filter((n) => /^asa\d+_/.test(n) &&
  fs.statSync(path.join(repo, "steps", n)).isDirectory()).sort();
const isViewer = (s) => /#include "common\/app\.h"/.test(fs.readFileSync(path.join(repo, "steps", s, "main.cpp"), "utf8"));
const webSteps = webDir && exists(path.join(webDir, "steps.txt"))
  ? fs.readFileSync(path.join(webDir, "steps.txt"), "utf8").split("\n").filter(Boolean) : [];
const docsPages = fs.readdirSync(path.join(repo, "docs")).filter((n) => n.endsWith(".md"));
const koDir = path.join(repo, "docs/ko");
const koPages = exists(koDir) ? fs.readdirSync(koDir).filter((n) => n.endsWith(".md")) : [];

// One line of "what it adds" per step, from the README's series table.
function seriesTable(readme) {
  const found = {};
  if (!exists(path.join(repo, readme))) return found;
  for (const line of fs.readFileSync(path.join(repo, readme), "utf8").split("\n")) {
    // | [asa01_text_read](steps/asa01_text_read/) | 1.1, a simple 3D model | what it adds |
    const m = /^\|\s*\[?(asa\d+_\w+)\]?[^|]*\|\s*([\d.]+),?\s*([^|]*?)\s*\|\s*(.*?)\s*\|\s*$/.exec(line);
    if (m) found[m[1]] = { lesson: m[2], title: m[3], what: m[4] };
  }
  return found;
}
const adds = seriesTable("README.md");
const addsKo = seriesTable("README.ko.md");  // the same table in Korean

// The page in the other language of a source file, if there is one: docs/X.md and
// docs/ko/X.md, DIR/README.md and DIR/README.ko.md.
function otherLanguage(repoPath) {
  let other = null;
  if (/^docs\/ko\/[^/]+\.md$/.test(repoPath)) other = "docs/" + repoPath.slice("docs/ko/".length);
  else if (/^docs\/[^/]+\.md$/.test(repoPath)) other = "docs/ko/" + repoPath.slice("docs/".length);
  else if (/(^|\/)README\.ko\.md$/.test(repoPath)) other = repoPath.replace(/README\.ko\.md$/, "README.md");
  else if (/(^|\/)README\.md$/.test(repoPath)) other = repoPath.replace(/README\.md$/, "README.ko.md");
  return other && exists(path.join(repo, other)) ? other : null;
}
const isKorean = (repoPath) => /^docs\/ko\//.test(repoPath) || /README\.ko\.md$/.test(repoPath);

// --- Where a repository file goes in the site ----------------------------------------
// Docs pages are at the top; any other file or folder under repo/ (queued, made later).
const queue = new Map();  // repo-relative path -> output file
function siteFileFor(repoPath) {
  const norm = repoPath.replace(/\/+$/, "");
  if (/^docs\/(ko\/)?[^/]+\.md$/.test(norm)) {
    const dir = norm.startsWith("docs/ko/") ? path.join(out, "ko") : out;
    return path.join(dir, path.basename(norm, ".md") === "index" ? "index.html" : path.basename(norm, ".md") + ".html");
  }
  const abs = path.join(repo, norm);
  if (!exists(abs)) return null;
  let target;
  if (fs.statSync(abs).isDirectory()) target = path.join(out, "repo", norm, "index.html");
  else if (/\.(png|jpe?g|gif|bmp|svg)$/i.test(norm)) target = path.join(out, "repo", norm);
  else target = path.join(out, "repo", norm + ".html");
  if (!queue.has(norm)) queue.set(norm, target);
  return target;
}

// A heading's anchor as GitHub makes it: the text without its Markdown, lower case,
// without punctuation (letters of every script kept), spaces as hyphens.
function headingSlug(text) {
  return text.replace(/`([^`]*)`/g, "$1").replace(/\[([^\]]*)\]\([^)]*\)/g, "$1").replace(/\*{1,2}([^*]+)\*{1,2}/g, "$1")
    .toLowerCase().replace(/[^\p{L}\p{M}\p{N}_\- ]/gu, "").replace(/ /g, "-");
}

// Markdown with its links rewritten to the site.
const broken = [];
function renderMarkdown(text, sourceRepoPath, pageFile) {
  const marked = new Marked({ gfm: true });
  marked.use({
    walkTokens(token) {
      if (token.type !== "link" && token.type !== "image") return;
      const href = token.href;
      if (/^(https?:|mailto:|#)/.test(href)) return;
      const [p, anchor] = href.split("#");
      const repoPath = path.posix.normalize(path.posix.join(path.posix.dirname(sourceRepoPath), decodeURI(p)));
      const target = repoPath.startsWith("..") ? null
        : repoPath.startsWith("build-site/") ? path.join(out, repoPath.slice("build-site/".length)) : siteFileFor(repoPath);
      if (!target) { broken.push(`${sourceRepoPath}: ${href}`); return; }
      token.href = rel(pageFile, target) + (anchor ? "#" + anchor : "");
    },
  });
  // Headings get the ids GitHub gives them, so a link to PAGE.md#heading lands on the site too.
  const ids = new Map();
  marked.use({ renderer: { heading({ tokens, depth, text }) {
    const slug = headingSlug(text), n = ids.get(slug) || 0;
    ids.set(slug, n + 1);
    return `<h${depth} id="${escapeHtml(n ? `${slug}-${n}` : slug)}">${this.parser.parseInline(tokens)}</h${depth}>\n`;
  } } });
  marked.use({ renderer: { code({ text: code, lang }) {
    const language = lang && hljs.getLanguage(lang) ? lang : null;
    const html = language ? hljs.highlight(code, { language }).value : escapeHtml(code);
    return `<pre><code class="hljs${language ? " language-" + language : ""}">${html}</code></pre>\n`;
  } } });
  return marked.parse(text);
}

// --- Page frame ----------------------------------------------------------------------
// source: the repository file the page shows (for its language and the switch).
function page(file, title, body, { head = "", scripts = "", source = null, lang = null } = {}) {
  const css = rel(file, path.join(out, "site.css"));
  const hl = rel(file, path.join(out, "vendor/github.min.css"));
  const ko = lang ? lang === "ko" : Boolean(source && isKorean(source));
  const home = rel(file, path.join(out, ko ? "ko/index.html" : "index.html"));
  const other = source && otherLanguage(source);
  const otherFile = other && (other.startsWith("docs/") && steps.includes(path.basename(other, ".md"))
    ? path.join(other.startsWith("docs/ko/") ? path.join(out, "ko") : out, path.basename(other, ".md") + ".html")
    : siteFileFor(other));
  const switchLink = otherFile ? (ko
    ? ` <a class="lang" href="${rel(file, otherFile)}" hreflang="en" lang="en">English</a>`
    : ` <a class="lang" href="${rel(file, otherFile)}" hreflang="ko" lang="ko">한국어</a>`) : "";
  const tagline = ko ? "3ds Max ASE 파일을 읽고 그리기, 한 단계씩" : "3ds Max ASE files, read and drawn, one lesson at a time";
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, `<!doctype html>
<html lang="${ko ? "ko" : "en"}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${escapeHtml(title)}</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="${hl}">
${head}<link rel="stylesheet" href="${css}">
</head>
<body>
<header class="site"><a href="${home}">ase-lessons</a> <span>${tagline}</span>${switchLink}</header>
<main>
${body}
</main>
${scripts}</body>
</html>
`);
}

function codeListing(text, language) {
  const lines = text.replace(/\n$/, "").split("\n");
  const html = language && hljs.getLanguage(language) ? hljs.highlight(text.replace(/\n$/, ""), { language }).value
    : escapeHtml(text.replace(/\n$/, ""));
  const numbers = lines.map((_, i) => i + 1).join("\n");
  return `<div class="listing"><pre class="ln" aria-hidden="true">${numbers}</pre><pre><code class="hljs">${html}</code></pre></div>`;
}
const languageOf = (name) => ({ ".cpp": "cpp", ".h": "cpp", ".c": "c", ".sh": "bash", ".py": "python", ".js": "javascript",
  ".mjs": "javascript", ".txt": "plaintext", ".cmake": "cmake", ".json": "json", ".html": "xml", ".css": "css",
  ".ase": "plaintext", ".vert": "glsl", ".frag": "glsl" })[path.extname(name).toLowerCase()] || (name === "CMakeLists.txt" ? "cmake" : "plaintext");

// --- Vendored browser files ------------------------------------------------------------
const vendor = path.join(out, "vendor");
fs.mkdirSync(vendor, { recursive: true });
const nm = path.join(repo, "web/node_modules");
fs.copyFileSync(path.join(nm, "highlight.js/styles/github.min.css"), path.join(vendor, "github.min.css"));
fs.copyFileSync(path.join(nm, "diff2html/bundles/css/diff2html.min.css"), path.join(vendor, "diff2html.min.css"));
fs.copyFileSync(path.join(nm, "diff2html/bundles/js/diff2html-ui.min.js"), path.join(vendor, "diff2html-ui.min.js"));
fs.copyFileSync(path.join(repo, "docs/site/site.css"), path.join(out, "site.css"));
fs.copyFileSync(path.join(repo, "docs/site/diff.js"), path.join(out, "diff.js"));
if (webDir) fs.cpSync(webDir, path.join(out, "live"), { recursive: true });

// --- The lesson pages ------------------------------------------------------------------
function stepDiff(step, index) {
  if (index > 0) {
    const r = spawnSync("bash", [path.join(repo, "docs/step-diff.sh"), step], { encoding: "utf8", maxBuffer: 64 << 20 });
    if (r.status !== 0) throw new Error(`docs/step-diff.sh ${step}: ${r.stderr}`);
    // "--- asa04_viewer_basic/main.cpp" -> "--- a/main.cpp": the file names stay the same.
    const text = r.stdout.replace(/^(---|\+\+\+) asa\d+_\w+\//gm, (m, sign) => `${sign} ${sign === "---" ? "a" : "b"}/`)
      .replace(/^diff -ruN (?:'?--exclude=\S+?'? )*(asa\d+_\w+)\/(\S+) (asa\d+_\w+)\/(\S+)$/gm, "diff -ruN a/$2 b/$4");
    return { text, from: steps[index - 1] };
  }
  // The first step: its whole code, as a diff against nothing.
  const empty = fs.mkdtempSync(path.join(out, ".empty-"));
  const r = spawnSync("diff", ["-ruN", "--exclude=README.md", "--exclude=README.ko.md", empty, path.join(repo, "steps", step)], { encoding: "utf8" });
  fs.rmSync(empty, { recursive: true });
  const text = r.stdout.split(empty + "/").join("a/").split(path.join(repo, "steps", step) + "/").join("b/")
    .replace(/^(---|\+\+\+) ([^\t]*)\t.*$/gm, "$1 $2").replace(/^--- a\/\S+$/gm, "--- /dev/null");
  return { text, from: null };
}

// The words of a lesson page in each language.
const words = {
  en: { series: "the series", live: "Live: the step's own code, built for WebGL 2. Drag to orbit, G grid, F wireframe, Space play/pause.",
    full: "Open it full page", own: "(open your own ASE file there).", running: "running in the browser",
    noWeb: "(No web build was found when this site was built: run <code>cmake --build --preset web</code>.)",
    golden: "the golden picture", shot: (g) => `The screenshot: <code>${g}</code>, rendered headless and checked by the snapshot test.`,
    prints: (a) => `What the step prints for its lesson model: ${a} (a text step: no window).`,
    noPage: (st) => `(No teacher's page docs/${st}.md yet.)`, section: (n) => `Section ${n}`,
    diffTitle: (st, from) => from ? `The code: ${st} against ${from}` : `The code: all of ${st} (the first step)`,
    diffText: (st, from) => `The output of <code>bash docs/step-diff.sh ${st}</code>${from ? "" : " (here against an empty folder)"}: every step is the one before plus its lesson, so this is the lesson.` },
  ko: { series: "강좌 목록", live: "실시간: 이 단계의 코드를 WebGL 2로 빌드한 것입니다. 끌면 카메라가 돌고, G 그리드, F 와이어프레임, Space 재생/정지.",
    full: "전체 화면으로 열기", own: "(거기서 자신의 ASE 파일을 열 수 있습니다).", running: "브라우저에서 실행 중",
    noWeb: "(사이트를 만들 때 웹 빌드가 없었습니다: <code>cmake --build --preset web</code>을 실행하세요.)",
    golden: "골든 그림", shot: (g) => `스크린숏: <code>${g}</code>, 화면 없이 렌더링하고 스냅숏 테스트가 확인한 그림입니다.`,
    prints: (a) => `이 단계가 예제 모델에 대해 출력하는 내용: ${a} (텍스트 단계라 창이 없습니다).`,
    noPage: (st) => `(아직 docs/ko/${st}.md가 없습니다.)`, section: (n) => `${n}절`,
    diffTitle: (st, from) => from ? `코드: ${st}와 ${from}의 차이` : `코드: ${st}의 전부 (첫 단계)`,
    diffText: (st, from) => `<code>bash docs/step-diff.sh ${st}</code>의 출력입니다${from ? "" : " (여기서는 빈 폴더와 비교)"}. 각 단계는 앞 단계에 한 강의를 더한 것이므로, 이것이 곧 그 강의입니다.` },
};
const lessonFile = (lang, st) => path.join(lang === "ko" ? path.join(out, "ko") : out, st + ".html");
const hasLesson = (lang, st) => lang === "en" || exists(path.join(repo, `docs/ko/${st}.md`));

function lessonPage(step, i, lang) {
  const w = words[lang];
  const file = lessonFile(lang, step);
  const docPath = lang === "ko" ? `docs/ko/${step}.md` : `docs/${step}.md`;
  const info = (lang === "ko" ? addsKo[step] : null) || adds[step] || { lesson: "", what: "" };
  const infoSource = lang === "ko" && addsKo[step] ? "README.ko.md" : "README.md";
  const viewer = isViewer(step);
  const golden = `tests/golden/${step}/default.${viewer ? "png" : "txt"}`;
  // A neighbour without a Korean page is linked in English.
  const link = (st) => rel(file, lessonFile(hasLesson(lang, st) ? lang : "en", st));
  const home = rel(file, path.join(lang === "ko" ? path.join(out, "ko") : out, "index.html"));
  const nav = `<nav class="steps">${i > 0 ? `<a href="${link(steps[i - 1])}" rel="prev">← ${steps[i - 1]}</a>` : "<span></span>"}
  <a href="${home}">${w.series}</a>
  ${i + 1 < steps.length ? `<a href="${link(steps[i + 1])}" rel="next">${steps[i + 1]} →</a>` : "<span></span>"}</nav>`;
  let panel;
  if (viewer) {
    const img = siteFileFor(golden);
    const liveDir = rel(file, path.join(out, "live", step)) + "/";
    const live = webSteps.includes(step)
      ? `<figure class="live"><iframe src="${liveDir}?size=480x360&embed=1" title="${step} ${w.running}" width="500" height="480"></iframe>
  <figcaption>${w.live} <a href="${liveDir}">${w.full}</a> ${w.own}</figcaption></figure>`
      : `<p class="note">${w.noWeb}</p>`;
    panel = `<section class="panel"><figure class="golden"><img src="${rel(file, img)}" width="480" height="360" alt="${step}: ${w.golden}">
  <figcaption>${w.shot(golden)}</figcaption></figure>
  ${live}</section>`;
  } else {
    const txt = fs.readFileSync(path.join(repo, golden), "utf8");
    const shown = txt.split("\n").slice(0, 40).join("\n");
    panel = `<section class="panel"><figure class="output"><pre>${escapeHtml(shown)}${txt.split("\n").length > 41 ? "\n…" : ""}</pre>
  <figcaption>${w.prints(`<a href="${rel(file, siteFileFor(golden))}"><code>${golden}</code></a>`)}</figcaption></figure></section>`;
  }
  // The notes without their own copy of the screenshot (the panel above shows it).
  const noteText = exists(path.join(repo, docPath)) ? fs.readFileSync(path.join(repo, docPath), "utf8")
    .split("\n").filter((l) => !/^\s*!\[/.test(l) || !l.includes(`](${lang === "ko" ? "../../" : "../"}${golden})`)).join("\n") : "";
  const notes = noteText
    ? renderMarkdown(noteText, docPath, file)
    : `<h1>${step}</h1><p>${w.noPage(step)}</p>`;
  const diff = stepDiff(step, i);
  const body = `${nav}
<p class="lesson-line">${escapeHtml(w.section(info.lesson))}${info.title ? ", " + escapeHtml(info.title) : ""}: ${renderMarkdown(info.what, infoSource, file).replace(/^<p>|<\/p>\s*$/g, "")}</p>
${panel}
<article class="notes">
${notes}
</article>
<section class="diff">
<h2 id="diff">${w.diffTitle(step, diff.from)}</h2>
<p>${w.diffText(step, diff.from)}</p>
<script type="application/json" id="diff-data">${JSON.stringify(diff.text).replace(/</g, "\\u003c")}</script>
<div id="diff-view"></div>
</section>
${nav}`;
  const to = (name) => rel(file, path.join(out, name));
  page(file, `${step} - ase-lessons`, body, {
    head: `<link rel="stylesheet" href="${to("vendor/diff2html.min.css")}">\n`,
    scripts: `<script src="${to("vendor/diff2html-ui.min.js")}"></script>\n<script src="${to("diff.js")}"></script>\n`,
    source: docPath, lang,
  });
}

for (const [i, step] of steps.entries()) {
  lessonPage(step, i, "en");
  if (hasLesson("ko", step)) lessonPage(step, i, "ko");
}

const firstHeading = (name) => {
  const m = /^#\s+(.*)$/m.exec(fs.readFileSync(path.join(repo, "docs", name), "utf8"));
  return m ? m[1].replace(/`/g, "") : path.basename(name, ".md");
};

// --- The other docs pages, the index (each language) ------------------------------------
function docsPage(name, lang) {
  const step = path.basename(name, ".md");
  if (steps.includes(step)) return;
  const source = lang === "ko" ? `docs/ko/${name}` : `docs/${name}`;
  const file = siteFileFor(source);
  let body = renderMarkdown(fs.readFileSync(path.join(repo, source), "utf8"), source, file);
  if (name === "index.md") {
    const table = lang === "ko" ? addsKo : adds;
    const cards = steps.map((s) => {
      const thumb = isViewer(s) ? `<img src="${rel(file, siteFileFor(`tests/golden/${s}/default.png`))}" width="240" height="180" alt="${s}">`
        : `<pre class="thumb">${escapeHtml(fs.readFileSync(path.join(repo, `tests/golden/${s}/default.txt`), "utf8").split("\n").slice(0, 9).join("\n"))}</pre>`;
      const a = table[s] || adds[s] || { lesson: "", what: "" };
      const from = table[s] ? (lang === "ko" ? "README.ko.md" : "README.md") : "README.md";
      const target = rel(file, lessonFile(hasLesson(lang, s) ? lang : "en", s));
      return `<li><a href="${target}">${thumb}<strong>${a.lesson} ${s}</strong></a><span>${renderMarkdown(a.what, from, file).replace(/^<p>|<\/p>\s*$/g, "")}</span></li>`;
    }).join("\n");
    const pages = lang === "ko" ? koPages : docsPages;
    const more = pages.filter((n) => n !== "index.md" && !steps.includes(path.basename(n, ".md")))
      .map((n) => `<a href="${path.basename(n, ".md")}.html">${escapeHtml(firstHeading(lang === "ko" ? "ko/" + n : n))}</a>`);
    if (lang === "ko") {
      more.push(...docsPages.filter((n) => n !== "index.md" && !steps.includes(path.basename(n, ".md")) && !koPages.includes(n))
        .map((n) => `<a href="../${path.basename(n, ".md")}.html" hreflang="en">${escapeHtml(firstHeading(n))} (English)</a>`));
    }
    const intro = lang === "ko"
      ? `<h1>강좌</h1>
<p>3ds Max의 ASE 파일을 읽고 그 안의 모델을 그리는 강좌입니다. Direct3D 9 강좌를 OpenGL로 옮겼습니다. 단계마다 그 단계의 그림, 브라우저에서 바로 실행되는 단계, 선생님용 설명, 그 강의가 더하는 코드를 보여 줍니다. 아직 번역되지 않은 단계는 영어 페이지로 연결됩니다.</p>`
      : `<h1>The course</h1>
<p>A lesson series that reads 3ds Max ASE files and draws what they hold, ported from a Direct3D 9 course to OpenGL. Each lesson page shows the step's picture, runs the step in your browser, gives the teacher's notes and the code the lesson adds.</p>`;
    body = `${intro}
<ol class="cards">
${cards}
</ol>
<p>${lang === "ko" ? "다른 페이지" : "More pages"}: ${more.join(" · ")}.</p>
${body}`;
  }
  const title = name === "index.md" ? (lang === "ko" ? "ase-lessons 선생님용" : "ase-lessons for teachers") : path.basename(name, ".md");
  page(file, `${title} - ase-lessons`, body, { source, lang });
}
for (const name of docsPages) docsPage(name, "en");
for (const name of koPages) docsPage(name, "ko");

// --- Repository files the pages link to (and the files those link to) ----------------------
const made = new Set();
while ([...queue.keys()].some((k) => !made.has(k))) {
  for (const [repoPath, file] of [...queue.entries()]) {
    if (made.has(repoPath)) continue;
    made.add(repoPath);
    const abs = path.join(repo, repoPath);
    if (fs.statSync(abs).isDirectory()) {
      const entries = fs.readdirSync(abs).filter((n) => !n.startsWith(".")).sort();
      const items = entries.map((n) => {
        const target = siteFileFor(`${repoPath}/${n}`);
        return `<li><a href="${rel(file, target)}">${escapeHtml(n)}${fs.statSync(path.join(abs, n)).isDirectory() ? "/" : ""}</a></li>`;
      }).join("\n");
      const readme = entries.includes("README.md")
        ? `<article class="readme">${renderMarkdown(fs.readFileSync(path.join(abs, "README.md"), "utf8"), `${repoPath}/README.md`, file)}</article>` : "";
      page(file, `${repoPath}/ - ase-lessons`, `<h1><code>${escapeHtml(repoPath)}/</code></h1><ul class="files">${items}</ul>${readme}`);
    } else if (/\.(png|jpe?g|gif|bmp|svg)$/i.test(repoPath)) {
      fs.mkdirSync(path.dirname(file), { recursive: true });
      fs.copyFileSync(abs, file);
    } else if (repoPath.endsWith(".md")) {
      page(file, `${repoPath} - ase-lessons`, renderMarkdown(fs.readFileSync(abs, "utf8"), repoPath, file), { source: repoPath });
    } else {
      const size = fs.statSync(abs).size;
      const text = size > 400000 ? fs.readFileSync(abs, "utf8").slice(0, 400000) + "\n… (cut: the file has " + size + " bytes)\n"
        : fs.readFileSync(abs, "utf8");
      page(file, `${repoPath} - ase-lessons`, `<h1><code>${escapeHtml(repoPath)}</code></h1>${codeListing(text, languageOf(repoPath))}`);
    }
  }
}

if (broken.length) {
  console.error("links to files that do not exist:\n  " + broken.join("\n  "));
  process.exit(1);
}
const pages = [];
(function walk(d) {
  for (const n of fs.readdirSync(d)) {
    const p = path.join(d, n);
    if (fs.statSync(p).isDirectory()) { if (n !== "live" && n !== "vendor") walk(p); }
    else if (n.endsWith(".html")) pages.push(path.relative(out, p));
  }
})(out);
fs.writeFileSync(path.join(out, "pages.txt"), pages.sort().join("\n") + "\n");
console.log(`site: ${pages.length} pages in ${out} (${steps.length} lessons${webDir ? ", live canvases from " + webDir : ""})`);
