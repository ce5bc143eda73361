#!/usr/bin/env bash
# Runs every cargo-fuzz target of fuzz/ for SECONDS each, one after another
# (docs/fuzzing.md): builds first, seeds an empty corpus from our own FMUs,
# keeps the corpus in fuzz/corpus/TARGET/ and any crash reproducer in
# fuzz/artifacts/TARGET/. Usage: scripts/fuzz.sh SECONDS [TARGET...]
#   TARGETs: archive md abi (default: all three)
#   FUZZ_JOBS=N   run N libFuzzer workers per target (default 1: the machine is shared)
#   FUZZ_MINIMIZE=1  minimize each corpus (cargo fuzz cmin) after its run
set -euo pipefail
shopt -s nullglob

usage() { echo "usage: scripts/fuzz.sh SECONDS [archive|md|abi ...]" >&2; exit 2; }
[[ $# -ge 1 && "$1" =~ ^[0-9]+$ && "$1" -gt 0 ]] || usage
secs=$1; shift
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(archive md abi)
for t in "${targets[@]}"; do
  case $t in archive|md|abi) ;; *) echo "unknown target '$t' (archive, md, abi)" >&2; exit 2;; esac
done

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

if ! rustup run nightly rustc --version >/dev/null 2>&1; then
  echo "error: the nightly toolchain is missing (cargo-fuzz needs it): rustup toolchain install nightly" >&2
  exit 1
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
  echo "error: cargo-fuzz is missing: cargo install cargo-fuzz --locked" >&2
  exit 1
fi

echo "== building the fuzz targets (cargo +nightly fuzz build)"
cargo +nightly fuzz build

# Seed an empty corpus from the project's own FMUs and their XML: each
# .fmu made by `wheelroad fmu` is copied with its shared library cut to 512
# bytes (the reader only checks that it is there; megabyte seeds would slow
# every mutation).
seed() {
  local fmus
  fmus=$(mktemp -d)
  echo "== seeding fuzz/corpus from our own FMUs (wheelroad fmu --out $fmus)"
  cargo run --release --quiet -- fmu --out "$fmus"
  python3 - "$fmus" fuzz/corpus <<'PY'
import pathlib, sys, zipfile
src, corpus = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
(corpus / "archive").mkdir(parents=True, exist_ok=True)
(corpus / "md").mkdir(parents=True, exist_ok=True)
for fmu in sorted(src.glob("*.fmu")):
    with zipfile.ZipFile(fmu) as zin, zipfile.ZipFile(corpus / "archive" / fmu.name, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            data = zin.read(info)
            if info.filename.endswith(".so"):
                data = data[:512]
            if info.filename == "modelDescription.xml":
                (corpus / "md" / (fmu.stem + ".xml")).write_bytes(data)
            zout.writestr(info, data)
PY
  rm -rf "$fmus"
  cp modelDescription/*.xml fuzz/corpus/md/
}
for t in "${targets[@]}"; do
  mkdir -p "fuzz/corpus/$t" "fuzz/artifacts/$t"
  if [[ $t != abi && -z $(ls -A "fuzz/corpus/$t") ]]; then seed; fi
done

status=0
for t in "${targets[@]}"; do
  echo "== $t: ${secs}s"
  extra=()
  [[ -f fuzz/dict/$t.dict ]] && extra+=(-dict="fuzz/dict/$t.dict")
  # abi: long enough for a few hundred calls (libFuzzer's default grows from 4 bytes).
  [[ $t == abi ]] && extra+=(-max_len=1200)
  [[ ${FUZZ_JOBS:-1} -gt 1 ]] && extra+=(-jobs="$FUZZ_JOBS" -workers="$FUZZ_JOBS")
  mkdir -p target/fuzz-logs
  # The log (execs/s, coverage) goes to target/fuzz-logs/TARGET.log.
  if ! cargo +nightly fuzz run "$t" "fuzz/corpus/$t" -- \
      -max_total_time="$secs" -timeout=20 -rss_limit_mb=1500 -print_final_stats=1 \
      -artifact_prefix="fuzz/artifacts/$t/" "${extra[@]}" \
      2>&1 | tee "target/fuzz-logs/$t.log"; then
    echo "!! $t found a crash: see fuzz/artifacts/$t/ (reproduce: cargo +nightly fuzz run $t fuzz/artifacts/$t/<file>)" >&2
    status=1
  fi
  if [[ ${FUZZ_MINIMIZE:-0} == 1 ]]; then
    cargo +nightly fuzz cmin "$t" "fuzz/corpus/$t"
  fi
done
exit $status
