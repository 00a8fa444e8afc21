#!/usr/bin/env bash
# ctest: build the .deb with cpack from this build, check its control fields, unpack it into a
# scratch root (dpkg -x) and run the unpacked frenetix there on the embedded scenario.
# Usage: run_deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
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
for lib in $(ldd "$scratch/root/usr/bin/frenetix" | awk '/=>/ {print $3}'); do
  owner=$(owner_of "$lib")
  if [ -z "$owner" ]; then
    echo "no Debian package owns $lib" >&2
    exit 1
  fi
  if ! grep -qw -- "$owner" <<<"$depends"; then
    echo "$lib (package $owner) is linked but not in Depends: $depends" >&2
    exit 1
  fi
done
cd "$scratch"
"$scratch/root/usr/bin/frenetix" default-scenario . >/dev/null
"$scratch/root/usr/bin/frenetix" info ZAM_FrenetixDemo-1_1_T-1.xml
"$scratch/root/usr/bin/frenetix" route ZAM_FrenetixDemo-1_1_T-1.xml >/dev/null
echo "deb unpacked and runs: ok"
