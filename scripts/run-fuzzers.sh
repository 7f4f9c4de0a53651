#!/usr/bin/env bash
# Runs every libFuzzer target in BUILD_DIR for SECONDS each, starting from the committed
# seed corpus fuzz/corpus/<target>/. New inputs go to a scratch copy, never into the repo.
# Any crash, leak or sanitizer report fails the run and keeps the reproducer in
# fuzz/artifacts/.
set -euo pipefail
build_dir=${1:?build dir}
seconds=${2:-30}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$root/fuzz/artifacts"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for src in "$root"/fuzz/*.cpp; do
  name=$(basename "$src" .cpp)
  work=$(mktemp -d)
  if [ -d "$root/fuzz/corpus/$name" ]; then cp -r "$root/fuzz/corpus/$name/." "$work/"; fi
  dict=()
  if [ -f "$root/fuzz/$name.dict" ]; then dict=(-dict="$root/fuzz/$name.dict"); fi
  echo "fuzz: $name for ${seconds}s"
  if ! "$build_dir/$name" "$work" "${dict[@]}" -max_total_time="$seconds" -max_len=8192 \
      -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$root/fuzz/artifacts/$name-" \
      -print_final_stats=0 >"$work.log" 2>&1; then
    echo "fuzz: $name FAILED"; tail -n 60 "$work.log"; status=1
  else
    grep -E '^#[0-9]+.*DONE' "$work.log" | tail -n 1 || true
  fi
  rm -rf "$work" "$work.log"
done
exit $status
