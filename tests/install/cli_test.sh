#!/bin/sh
# SPDX-License-Identifier: MIT
# The installed binary uses its installed files, never the build tree's: run where there is no
# configs/default.toml it bakes PREFIX/share/brdfbake/default.toml and says so (the manifest
# naming it without the prefix), a preview uses the installed OpenColorIO module, its presets are
# the installed ones, and `chart` draws with the installed PREFIX/share/brdfbake/scripts/chart.py.
# Usage: cli_test.sh BUILD_DIR WORK_DIR
set -eu
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work/run"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
fail() { echo "install cli test: $*" >&2; exit 1; }
cd "$work/run"

"$prefix/bin/brdfbake" bake --only eavg -o out >"$work/bake.log" 2>&1 || fail "the bake failed: $(cat "$work/bake.log")"
grep -q "baking the installed $prefix/share/brdfbake/default.toml" "$work/bake.log" || fail "no note of the installed recipe in: $(cat "$work/bake.log")"
[ -f out/eavg.exr ] || fail "no out/eavg.exr"
grep -q '"installed": "default.toml"' out/manifest.json || fail "the manifest does not name the installed default.toml"
! grep -q "$prefix" out/manifest.json || fail "the manifest holds the prefix $prefix"

# A preview: the installed binary opens the installed OpenColorIO module (LD_DEBUG names the file).
printf '[[table]]\nname = "e"\nkind = "energy"\nsize = [8, 8]\nformats = ["png"]\n' >preview.toml
LD_DEBUG=files "$prefix/bin/brdfbake" bake preview.toml -o previews >"$work/preview.log" 2>&1 || fail "the preview bake failed: $(tail -3 "$work/preview.log")"
[ -f previews/e.preview.png ] || fail "no previews/e.preview.png"
module=$(find "$prefix" -name libbrdfbake_ocio.so)
[ -n "$module" ] || fail "no libbrdfbake_ocio.so installed under $prefix"
grep -q "file=$module " "$work/preview.log" || fail "the installed binary did not load $module"

"$prefix/bin/brdfbake" bake --preset list >"$work/presets.log" 2>&1 || fail "--preset list failed"
grep -q "^ue4 " "$work/presets.log" || fail "no ue4 preset in: $(cat "$work/presets.log")"

# The chart's own numbers are tested elsewhere; here only which script draws it.
"$prefix/bin/brdfbake" chart --quick -o chart >"$work/chart.log" 2>&1 || true
grep -q "drawing with .* $prefix/share/brdfbake/scripts/chart.py$" "$work/chart.log" ||
  fail "chart does not draw with the installed script: $(grep drawing "$work/chart.log")"
echo "install cli test: the installed default recipe, presets and chart script"
