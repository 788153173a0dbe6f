#!/bin/sh
# SPDX-License-Identifier: MIT
# The README's library example: the C++ block of its "Library" section must be
# examples/library/main.cpp (without the SPDX line), which is built against brdfbake installed in
# a temporary prefix and run on examples/library/tables.toml. Its DFG values at mu = alpha = 0.5
# must meet tests/data/oracles.csv within the table's own error estimate plus the oracle's, and
# its files must be the bytes `brdfbake bake` writes for the same recipe.
# Usage: library_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
fail() { echo "library test: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/run"

python3 - "$source/README.md" "$source/examples/library/main.cpp" <<'PY' || fail "README.md's Library example is not examples/library/main.cpp"
import sys
readme, example = open(sys.argv[1]).read(), open(sys.argv[2]).read()
section = readme.split("\n## Library\n", 1)[1].split("\n## ", 1)[0]
block = section.split("```cpp\n", 1)[1].split("```\n", 1)[0]
body = example.split("\n", 1)[1]  # without "// SPDX-License-Identifier: MIT"
sys.exit(0 if block == body else 1)
PY

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
[ ! -e "$prefix/include/brdfbake/chart" ] || fail "the chart's header is installed"
# Only the public headers are installed, and they include only each other (the private ones,
# the kernels and writers, live under src/): a quoted include of anything else would not compile.
private=$(grep -rhoE '#include "[^"]+"' "$prefix/include/brdfbake" | grep -v '"brdfbake/' || true)
[ -z "$private" ] || fail "an installed header includes a private one: $private"
for h in integrate/half_vector_quadrature.h io/ktx2.h tables/keys.h; do
  [ ! -e "$prefix/include/brdfbake/$h" ] || fail "the private header $h is installed"
done
cmake -S "$source/examples/library" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 ||
  fail "configuring the example failed (see $work/configure.log)"
cmake --build "$work/build" >"$work/build.log" 2>&1 || fail "building the example failed (see $work/build.log)"

cd "$work/run"
cp "$source/examples/library/tables.toml" .
"$work/build/bake_example" tables.toml lib >"$work/example.log" 2>&1 || fail "the example failed: $(cat "$work/example.log")"
grep -q "^wrote 1 table(s) and lib/manifest.json$" "$work/example.log" || fail "unexpected output: $(cat "$work/example.log")"
for q in A B; do
  line=$(grep "^dfg $q(mu=0.5, alpha=0.5) = " "$work/example.log") || fail "no dfg $q at mu = alpha = 0.5 in: $(cat "$work/example.log")"
  python3 - "$source/tests/data/oracles.csv" "$q" "$line" <<'PY' || fail "dfg $q: $line is not the oracle's value"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["quantity"].startswith("splitsum_" + sys.argv[2] + " (")
        and r["masking"] == "smith_height_correlated" and float(r["mu"]) == 0.5 and float(r["alpha"]) == 0.5]
value, estimate = (float(w) for w in sys.argv[3].split(" = ")[1].split(" +- "))
oracle, oracle_error = float(rows[0]["value"]), float(rows[0]["est_error"])
print(f"dfg {sys.argv[2]}: {value!r} vs the oracle {oracle!r}: |difference| {abs(value - oracle):.1e} <= {estimate + oracle_error:.1e}")
sys.exit(0 if len(rows) == 1 and abs(value - oracle) <= estimate + oracle_error and estimate < 1e-8 else 1)
PY
done

"$prefix/bin/brdfbake" bake tables.toml -o cli -q || fail "brdfbake bake failed"
for f in dfg.exr dfg.ktx2 manifest.json; do
  cmp -s "lib/$f" "cli/$f" || fail "the library's $f differs from brdfbake bake's"
done
echo "library test: the README's example built against the installed package, its DFG values met the oracle, its files are brdfbake bake's"
