#!/usr/bin/env bash
# Builds the visualisation front end into host/web/dist from the npm registry's packages:
# three.js and the page's ES modules bundled and minified by esbuild into dist/app.js, with
# index.html and style.css beside it. dist/ is committed so `cargo build` needs no Node.js;
# CI runs this script and checks that dist/ did not change (`git diff --exit-code`).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund --loglevel=error
rm -rf dist
mkdir -p dist
npx --no-install esbuild src/main.js --bundle --minify --format=esm --target=es2020 \
  --legal-comments=eof --log-level=warning --outfile=dist/app.js
cp src/index.html src/style.css dist/
ls -l dist
