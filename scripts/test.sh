#!/usr/bin/env bash
# The whole test suite, from a fresh clone: creates .venv with the pinned
# fmpy (tests/python/requirements.txt) when it is missing or out of date,
# then checks formatting (cargo fmt --check) and lints (clippy, every target,
# any warning an error), then builds and runs every Rust test (unit,
# integration, fmpy cross-checks) in release mode, then every benchmark once
# (criterion's test mode). Extra arguments go to `cargo test` (and skip the
# benchmarks).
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
# cargo_retry ARGS...: cargo ARGS; when that fails while the target folder's
# .rustc_info.json holds a failed rustc probe, drops that cache and runs it once
# more. (Seen with cargo 1.95 on fresh clones, 2026-12-24: the target-information
# probe `rustc - --print=...` failed on input that was a stray rustc message, and
# cargo caches a failed probe, so every later cargo call fails the same way;
# deleting the cache file clears it. The cause is outside this project.)
cargo_retry() {
  if cargo "$@"; then
    return 0
  fi
  local info="${CARGO_TARGET_DIR:-target}/.rustc_info.json"
  if grep -q '"success":false' "$info" 2>/dev/null; then
    echo "scripts/test.sh: cargo cached a failed rustc probe in $info; removing it and running 'cargo $1' once more" >&2
    rm -f "$info"
    cargo "$@"
  else
    return 1
  fi
}
cargo fmt --check
cargo_retry clippy --release --locked --all-targets -- -D warnings
export WHEELROAD_PYTHON="$PWD/.venv/bin/python"
export WHEELROAD_REQUIRE_FMPY=1
cargo_retry test --release --locked --no-run
cargo test --release --locked "$@"
# Every benchmark once, as a smoke test (criterion's test mode, `--bench` not given: each
# routine runs once on a small size), so that a benchmark that no longer runs is found here
# and not by the next person measuring. Only for the whole suite (no extra arguments).
if [ $# -eq 0 ]; then
  cargo test --release --locked --bench '*'
fi
