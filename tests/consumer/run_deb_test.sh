#!/usr/bin/env bash
# ctest: build the .deb with cpack from this build, check its control fields, unpack it into a
# scratch root (dpkg -x) and run the unpacked frenetix there on the embedded scenario. With
# PYTHON (the build has the module): the same for python3-crfrenet, its module imported from the
# unpacked root and planning there.
# Usage: run_deb_test.sh BUILD_DIR [PYTHON]
set -euo pipefail
build=$1
python=${2:-}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" >/dev/null)
deb=$(ls "$scratch"/frenetix_*_amd64.deb)
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB"
dpkg-deb -f "$deb" Package Version Architecture Depends
dpkg-deb -f "$deb" Depends | grep -q "libtbb12"
dpkg-deb -c "$deb" >"$scratch/contents.txt"
grep -q "./usr/bin/frenetix$" "$scratch/contents.txt"
grep -q "./usr/share/frenetix/configs/planner.yaml$" "$scratch/contents.txt"
grep -q "./usr/lib/cmake/frenetix/frenetixConfig.cmake$" "$scratch/contents.txt"
dpkg-deb -x "$deb" "$scratch/root"
# Every shared library the binary links belongs to a package the .deb depends on (dpkg knows a
# file under /lib or /usr/lib, whichever its package shipped; both are one folder here).
depends=$(dpkg-deb -f "$deb" Depends)
owner_of() {
  local real
  real=$(readlink -f "$1")
  for p in "$1" "/usr$1" "$real" "${real#/usr}"; do
    if dpkg -S "$p" >/dev/null 2>&1; then
      dpkg -S "$p" | head -1 | cut -d: -f1
      return
    fi
  done
}
linked_libraries_are_depended_on() {  # BINARY DEPENDS
  local lib owner
  for lib in $(ldd "$1" | awk '/=>/ {print $3}'); do
    owner=$(owner_of "$lib")
    if [ -z "$owner" ]; then
      echo "no Debian package owns $lib" >&2
      exit 1
    fi
    if ! grep -qw -- "$owner" <<<"$2"; then
      echo "$lib (package $owner) is linked by $1 but not in Depends: $2" >&2
      exit 1
    fi
  done
}
linked_libraries_are_depended_on "$scratch/root/usr/bin/frenetix" "$depends"
cd "$scratch"
"$scratch/root/usr/bin/frenetix" default-scenario . >/dev/null
"$scratch/root/usr/bin/frenetix" info ZAM_FrenetixDemo-1_1_T-1.xml
"$scratch/root/usr/bin/frenetix" route ZAM_FrenetixDemo-1_1_T-1.xml >/dev/null
echo "deb unpacked and runs: ok"

[[ -n "$python" ]] || exit 0
pydeb=$(ls "$scratch"/python3-crfrenet_*_amd64.deb)
echo "package: $(basename "$pydeb"), $(du -k "$pydeb" | cut -f1) KiB"
pydepends=$(dpkg-deb -f "$pydeb" Depends)
echo "Depends: $pydepends"
grep -q "python3-numpy" <<<"$pydepends"
dpkg-deb -x "$pydeb" "$scratch/pyroot"
site=$(ls -d "$scratch"/pyroot/usr/lib/python3*/dist-packages)
module=$(ls "$site"/crfrenet/_core.*.so)
# The interpreter's own libraries (libpython, libm) are python3's; the rest must be depended on.
linked_libraries_are_depended_on "$module" "$pydepends, python3, libpython3.11"
# Imported from the unpacked package, from a folder with nothing beside it: its configs are its own.
mkdir -p "$scratch/pyrun"
cd "$scratch/pyrun"
env -u FRENETIX_CONFIG_DIR PYTHONPATH="$site" "$python" -c '
import sys, crfrenet
assert crfrenet.__file__.startswith(sys.argv[1]), crfrenet.__file__
assert str(crfrenet.config_dir()).startswith(sys.argv[1]), crfrenet.config_dir()
r = crfrenet.plan(crfrenet.default_scenario())
print("python3-crfrenet plans:", r.status, r.tr1)
assert r.valid
' "$site"
echo "python deb unpacked and runs: ok"
