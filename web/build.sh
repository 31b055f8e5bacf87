#!/usr/bin/env bash
# Builds the page into web/dist/, a static folder any file server can serve: the viewer
# compiled to wasm32 (release), wrapped by wasm-bindgen for ES modules, and the page's files.
# Needs the wasm32-unknown-unknown target and wasm-bindgen-cli at the wasm-bindgen crate's
# exact version (.ci/run installs both).
set -euo pipefail
cd "$(dirname "$0")/.."

version=$(grep -A1 '^name = "wasm-bindgen"$' Cargo.lock | sed -n 's/^version = "\(.*\)"$/\1/p')
if ! command -v wasm-bindgen >/dev/null 2>&1; then
  echo "web/build.sh: wasm-bindgen is missing: cargo install wasm-bindgen-cli --version $version" >&2
  exit 1
fi
have=$(wasm-bindgen --version | awk '{print $2}')
if [ "$have" != "$version" ]; then
  echo "web/build.sh: wasm-bindgen $have does not match the crate's $version:" \
    "cargo install wasm-bindgen-cli --version $version --force" >&2
  exit 1
fi
if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  echo "web/build.sh: the wasm32 target is missing: rustup target add wasm32-unknown-unknown" >&2
  exit 1
fi

cargo build --target wasm32-unknown-unknown --release -p epigraph-web
out=web/dist
rm -rf "$out"
mkdir -p "$out"
target=${CARGO_TARGET_DIR:-target}
wasm-bindgen --target web --no-typescript --out-dir "$out" \
  "$target/wasm32-unknown-unknown/release/epigraph_web.wasm"
cp web/index.html web/page.js web/controls.js web/input.js web/style.css "$out/"
echo "built $out: serve it with any static file server, e.g. python3 -m http.server -d $out 8080"
