#!/usr/bin/env bash
# Collects every .cdpm file of the examples, the stdlib and the test inputs
# into one seed directory for the fuzzers (file names are content hashes, so
# running it again adds nothing twice).
# usage: make_seed_corpus.sh OUT_DIR
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out_dir="${1:?usage: make_seed_corpus.sh OUT_DIR}"
mkdir -p "$out_dir"
count=0
for source_dir in examples stdlib tests/golden tests/hostile; do
  [ -d "$repo_root/$source_dir" ] || continue
  while IFS= read -r -d '' file; do
    # Inputs that work up to a resource limit take longer than the fuzzers'
    # per-input timeout by design, and a device import tests the loader's read
    # limit; the hostile-input tests check those. Symbolic links are left out
    # (-type f): the import tests link to /dev/zero and /etc/passwd.
    case "$file" in */limits/*) continue ;; esac
    grep -q 'import "/dev/' "$file" && continue
    hash="$(sha1sum "$file" | cut -c1-40)"
    cp "$file" "$out_dir/$hash"
    count=$((count + 1))
  done < <(find "$repo_root/$source_dir" -type f -name '*.cdpm' -size -1024k -print0)
done
echo "seed corpus: $count files from examples, stdlib and the test inputs in $out_dir"
