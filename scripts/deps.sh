# scripts/deps.sh: the Debian 12 packages hexcp needs, checked and installed.
# Sourced by scripts/run-main.sh and scripts/run-tests.sh; not run on its own.
#
#   hexcp_ensure_deps [EXTRA_PACKAGE...]
#
# Every package that dpkg does not report as "install ok installed" is missing.
# As root: `apt-get update` once, then `apt-get install -y` the missing ones.
# Otherwise: print the exact command to run as root and exit 1.
# Nothing is fetched from anywhere but the machine's Debian archive.

HEXCP_DEBIAN_PACKAGES=(
  cmake g++ make
  libgecode-dev
  libboost-dev libboost-program-options-dev
  libeigen3-dev
  doctest-dev
)

hexcp_ensure_deps() {
  local p missing=()
  for p in "${HEXCP_DEBIAN_PACKAGES[@]}" "$@"; do
    if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  if [[ "$(id -u)" -eq 0 ]]; then
    echo "hexcp: installing the missing Debian packages: ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y --no-install-recommends "${missing[@]}"
  else
    echo "hexcp: missing Debian packages: ${missing[*]}" >&2
    echo "hexcp: install them as root (e.g. with sudo), then run this again:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
}
