#!/usr/bin/env bash
# Makes sure the Debian 12 packages the build needs are installed. As root it installs what is
# missing with apt-get; otherwise it prints the one `sudo apt-get install` line and fails.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libtbb-dev libyaml-cpp-dev libtinyxml2-dev libfcl-dev libspdlog-dev
  libbenchmark-dev libgtest-dev libcli11-dev
  # NLopt: the bounded L-BFGS of the reference line optimiser (curvilinear/line_optimiser)
  libnlopt-dev
  # JSON reader for the tests that compare with the public checker's verdicts.json
  nlohmann-json3-dev
  # the function-size rule of .clang-tidy (tools/lint.sh, ctest Lint.FunctionSize)
  clang-tidy
  # SUMO for interactive scenarios: sumo (simulator, libtracicpp), sumo-tools (its CMake config)
  sumo sumo-tools
)
# The Python module crfrenet (python/): headers, pybind11; NumPy, pytest and mypy for its tests.
# FRENETIX_NO_PYTHON=1 leaves them out (the competition image builds without the module).
if [[ "${FRENETIX_NO_PYTHON:-0}" != 1 ]]; then
  packages+=(python3-dev pybind11-dev python3-numpy python3-pytest python3-mypy)
fi
if [[ -n "${FRENETIX_EXTRA_PACKAGES:-}" ]]; then
  read -r -a extra <<<"$FRENETIX_EXTRA_PACKAGES"
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

if [[ $(id -u) -eq 0 ]]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "missing Debian packages; install them with:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
