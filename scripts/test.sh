#!/usr/bin/env bash
# The whole test suite, from a fresh clone: creates .venv with the pinned
# fmpy (tests/python/requirements.txt) when it is missing or out of date,
# then checks formatting (cargo fmt --check) and lints (clippy, every target,
# any warning an error), then runs every Rust test (unit, integration, fmpy
# cross-checks) in release mode. Extra arguments go to `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
req=tests/python/requirements.txt
stamp=.venv/.requirements.sha256
want=$(sha256sum "$req" | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setting up .venv with the pinned Python packages ($req)"
  rm -rf .venv
  python3 -m venv .venv
  .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-cache-dir -r "$req"
  echo "$want" > "$stamp"
fi
# Clippy in the release profile shares the build scripts and proc macros the
# release tests build; the dependencies are only checked (metadata, no code).
# A toolchain installed with rustup's minimal profile lacks the two
# components: say how to add them instead of failing on "no such command".
for c in fmt clippy; do
  if ! cargo "$c" --version >/dev/null 2>&1; then
    echo "scripts/test.sh: 'cargo $c' is missing; add it with: rustup component add rustfmt clippy" >&2
    exit 1
  fi
done
cargo fmt --check
cargo clippy --release --locked --all-targets -- -D warnings
export WHEELROAD_PYTHON="$PWD/.venv/bin/python"
export WHEELROAD_REQUIRE_FMPY=1
cargo test --release --locked "$@"
