# Shared by submit.sh and sweep.sh (sourced, not run).

# The frenetix binary to submit: $1 if given, else $FRENETIX, else this repository's
# build/bin/frenetix, else frenetix on PATH; printed as an absolute path, or nothing.
frenetix_binary() {
    local here bin="${1:-${FRENETIX:-}}"
    here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
    if [[ -z "$bin" && -x "$here/../../build/bin/frenetix" ]]; then
        bin="$here/../../build/bin/frenetix"
    fi
    if [[ -z "$bin" ]]; then
        bin="$(command -v frenetix || true)"
    fi
    if [[ -n "$bin" && -x "$bin" ]]; then
        realpath "$bin"
    fi
}
