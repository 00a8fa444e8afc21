#!/usr/bin/env bash
# ctest: install this build into a scratch prefix, build tests/consumer against it with
# find_package(frenetix), plan the embedded scenario through the library; then copy the prefix
# elsewhere and run the copied frenetix binary there (relocatable: its configs come from the
# copy, not from the source tree). With PYTHON (the build has the module), the copied prefix's
# crfrenet is imported and plans there too, its configs its own copy's.
# Usage: run_consumer_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$1
src=$2
python=${3:-}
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

if [[ -n "$python" ]]; then
  site=$(cd ../frenetix/lib/python3*/dist-packages && pwd)
  # the README's check: python3 -c 'import crfrenet; print(crfrenet.plan("<scenario>").status)'
  status=$(env -u FRENETIX_CONFIG_DIR PYTHONPATH="$site" "$python" -c \
    'import crfrenet; print(crfrenet.plan("ZAM_FrenetixDemo-1_1_T-1.xml").status)')
  [[ "$status" == solved ]] || { echo "crfrenet from the copy: status $status" >&2; exit 1; }
  sed -i 's/^\(\s*\)spacing_m:/\1spacing_m_broken:/' "$site/crfrenet/configs/route.yaml"
  if env -u FRENETIX_CONFIG_DIR PYTHONPATH="$site" "$python" -c \
    'import crfrenet; crfrenet.plan("ZAM_FrenetixDemo-1_1_T-1.xml")' 2>pyerr.txt; then
    echo "a broken route.yaml in the copied crfrenet was not read" >&2
    exit 1
  fi
  grep -q "ConfigError: $site/crfrenet/configs/route.yaml" pyerr.txt
  echo "crfrenet from the relocated install: ok"
fi
echo "consumer and relocated install: ok"
