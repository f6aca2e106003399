// `make web` (or `npm run build` here): bundles src/ and uPlot into dist/ (minified, no source maps), the
// files fsdynd compiles in (server/CMakeLists.txt). The output depends only on src/, index.html and the
// versions pinned in package-lock.json, so a rebuild is byte-identical (docs/web.md "Building the page").
import * as esbuild from "esbuild";
import { createHash } from "node:crypto";
import { copyFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";

mkdirSync("dist", { recursive: true });
await esbuild.build({
  entryPoints: ["src/main.js"],
  bundle: true,
  minify: true,
  format: "iife",
  target: ["chrome100", "firefox100", "safari15"],
  legalComments: "eof",
  outfile: "dist/app.js",
});
const css = readFileSync("node_modules/uplot/dist/uPlot.min.css", "utf8") + "\n" + readFileSync("src/style.css", "utf8");
const out = await esbuild.transform(css, { loader: "css", minify: true });
writeFileSync("dist/app.css", out.code);
copyFileSync("index.html", "dist/index.html");
// The inputs' SHA-256, so that a test (tests/web/bundle_test.py, no Node needed) sees a source changed without
// `make web`.
const inputs = ["build.mjs", "index.html", "package-lock.json", ...readdirSync("src").sort().map((f) => "src/" + f)];
const sums = inputs.map((f) => createHash("sha256").update(readFileSync(f)).digest("hex") + "  " + f).join("\n");
writeFileSync("dist/sources.sha256", sums + "\n");
