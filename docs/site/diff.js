// docs/site/diff.js - draws a lesson page's code diff (diff2html, with highlight.js
// colours and line numbers) from the page's #diff-data.
"use strict";
(function () {
  const data = document.getElementById("diff-data");
  const target = document.getElementById("diff-view");
  if (!data || !target) return;
  const ui = new Diff2HtmlUI(target, JSON.parse(data.textContent), {
    drawFileList: true, fileListToggle: false, fileContentToggle: false, matching: "lines",
    outputFormat: "line-by-line", highlight: true, synchronisedScroll: true,
  });
  ui.draw();
  ui.highlightCode();
})();
