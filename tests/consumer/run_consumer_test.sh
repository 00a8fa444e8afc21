#!/usr/bin/env bash
# ctest: install this build into a scratch prefix, build tests/consumer against it with
# find_package(frenetix), plan the embedded scenario through the library; then copy the prefix
# elsewhere and run the copied frenetix binary there (relocatable: its configs come from the
# copy, not from the source tree). Usage: run_consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$src/tests/consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
"$scratch/consumer/consumer" "$scratch/prefix/share/frenetix/configs"

# Relocated: the prefix copied to another folder, run from a folder with nothing beside it.
mkdir -p "$scratch/elsewhere/run"
cp -a "$scratch/prefix" "$scratch/elsewhere/frenetix"
rm -rf "$scratch/prefix"
cd "$scratch/elsewhere/run"
bin=../frenetix/bin/frenetix
"$bin" default-scenario . >/dev/null
"$bin" plan ZAM_FrenetixDemo-1_1_T-1.xml --out out >plan.json
grep -q '"valid": true' plan.json
ls out/solution_*.xml >/dev/null
# The copy's configs are the ones read: a broken key there must be reported with the copy's path.
sed -i 's/^\(\s*\)spacing_m:/\1spacing_m_broken:/' ../frenetix/share/frenetix/configs/route.yaml
if "$bin" plan ZAM_FrenetixDemo-1_1_T-1.xml --out out2 2>err.txt; then
  echo "a broken route.yaml in the relocated prefix was not read" >&2
  exit 1
fi
grep -q "$scratch/elsewhere/frenetix/share/frenetix/configs/route.yaml" err.txt
echo "consumer and relocated install: ok"
